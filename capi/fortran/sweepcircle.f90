! SPDX-License-Identifier: MIT
! sweepcircle: Fortran bindings of the C API (<sweepcircle/sweepcircle.h>) through iso_c_binding.
!
! Compile this file into your program (a .mod file is compiler-specific, so it ships as source;
! CMake: ${sweepcircle_FORTRAN_MODULE_SOURCE}; pkg-config: --variable=fortran_module) and link
! sweepcircle::c.
!
! Two layers:
! - the Fortran one: sweepcircle_delaunay(x, y, mesh) or sweepcircle_delaunay(xy, mesh) with
!   native arrays (real(c_double) :: x(n), y(n) or xy(2, n)) and default-kind integers; the
!   mesh holds 1-based point and triangle numbers; errors name points from 1.
!   sweepcircle_check(x, y, mesh, status) is the exact verifier on such a mesh.
! - the C one, one to one (sweepcircle_triangulate, ...): 0-based uint32 indices, which appear as
!   integer(c_int32_t) -- exact below 2**31 -- with SWEEPCIRCLE_NONE = -1, and c_size_t counts.
module sweepcircle
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_int64_t, c_size_t, c_intptr_t, &
                                         c_double, c_char, c_ptr, c_null_ptr, c_null_char, &
                                         c_associated, c_f_pointer
  implicit none
  private

  ! Status codes (the C enum).
  integer(c_int), parameter, public :: SWEEPCIRCLE_OK = 0
  integer(c_int), parameter, public :: SWEEPCIRCLE_INVALID_ARGUMENT = 1
  integer(c_int), parameter, public :: SWEEPCIRCLE_NON_FINITE_INPUT = 2
  integer(c_int), parameter, public :: SWEEPCIRCLE_TOO_MANY_POINTS = 3
  integer(c_int), parameter, public :: SWEEPCIRCLE_OUT_OF_MEMORY = 4
  integer(c_int), parameter, public :: SWEEPCIRCLE_NOT_DELAUNAY = 5
  integer(c_int), parameter, public :: SWEEPCIRCLE_INTERNAL_ERROR = 6

  integer(c_int), parameter, public :: SWEEPCIRCLE_BASIN_NONE = 0
  integer(c_int), parameter, public :: SWEEPCIRCLE_BASIN_ANGLE = 1
  integer(c_int), parameter, public :: SWEEPCIRCLE_BASIN_RATIO = 2

  integer(c_int), parameter, public :: SWEEPCIRCLE_ALGORITHM_AUTOMATIC = 0
  integer(c_int), parameter, public :: SWEEPCIRCLE_ALGORITHM_SWEEP = 1
  integer(c_int), parameter, public :: SWEEPCIRCLE_ALGORITHM_INCREMENTAL = 2

  integer(c_int32_t), parameter, public :: SWEEPCIRCLE_NONE = -1  ! 0xffffffff as a signed value
  integer, parameter, public :: SWEEPCIRCLE_MESSAGE_SIZE = 256
  integer, parameter, public :: SWEEPCIRCLE_REASON_SIZE = 128

  type, bind(c), public :: sweepcircle_error
    integer(c_int) :: status = SWEEPCIRCLE_OK
    integer(c_size_t) :: index = 0
    integer(c_size_t) :: count = 0
    character(kind=c_char) :: message(SWEEPCIRCLE_MESSAGE_SIZE) = c_null_char
  end type

  ! The defaults are sweepcircle_options_default's.
  type, bind(c), public :: sweepcircle_options
    real(c_double) :: hash_k = 0
    integer(c_int) :: basin = SWEEPCIRCLE_BASIN_RATIO
    integer(c_int) :: canonical = 1
    integer(c_int) :: algorithm = SWEEPCIRCLE_ALGORITHM_AUTOMATIC
    integer(c_int) :: collect_stats = 0
  end type

  ! The run's statistics (see the C header); switch_reason as text: sweepcircle_reason(stats).
  type, bind(c), public :: sweepcircle_stats
    integer(c_size_t) :: sites = 0
    integer(c_int64_t) :: incircle_tests = 0
    integer(c_int64_t) :: orient2d_tests = 0
    integer(c_int64_t) :: flips = 0
    integer(c_int64_t) :: legalized_triangles = 0
    integer(c_int64_t) :: table_searches = 0
    integer(c_int64_t) :: list_searches = 0
    integer(c_int64_t) :: walk_triangles = 0
    integer(c_int64_t) :: basins_found = 0
    integer(c_int64_t) :: basin_triangles = 0
    integer(c_int64_t) :: finalization_triangles = 0
    integer(c_int64_t) :: deferred_sites = 0
    integer(c_int64_t) :: walk_steps = 0
    integer(c_size_t) :: hash_size = 0
    integer(c_int) :: algorithm_used = SWEEPCIRCLE_ALGORITHM_SWEEP
    integer(c_size_t) :: switched_after_sites = 0
    character(kind=c_char) :: switch_reason(SWEEPCIRCLE_REASON_SIZE) = c_null_char
    integer(c_size_t) :: frontier_largest = 0
    integer(c_size_t) :: frontier_final = 0
    real(c_double) :: seconds_initialization = 0
    real(c_double) :: seconds_triangulation = 0
    real(c_double) :: seconds_finalization = 0
  end type

  ! The C result. Release with sweepcircle_triangulation_free; read the arrays with
  ! sweepcircle_arrays. Declared here it starts empty (SWEEPCIRCLE_TRIANGULATION_INIT).
  type, bind(c), public :: sweepcircle_triangulation
    integer(c_size_t) :: num_points = 0
    integer(c_size_t) :: num_triangles = 0
    type(c_ptr) :: triangles = c_null_ptr
    type(c_ptr) :: halfedges = c_null_ptr
    integer(c_size_t) :: num_hull = 0
    type(c_ptr) :: hull = c_null_ptr
    type(c_ptr) :: vertex_of = c_null_ptr
    type(c_ptr) :: internal_ = c_null_ptr
    integer(c_intptr_t) :: check_ = 0
  end type

  ! A triangulation in Fortran terms: default-kind integers, numbers counted from 1.
  type, public :: sweepcircle_mesh
    integer :: num_points = 0                ! n, as passed
    integer :: num_triangles = 0
    integer, allocatable :: triangles(:, :)  ! (3, num_triangles): point numbers, counter-clockwise
    integer, allocatable :: neighbours(:, :) ! (3, num_triangles): neighbours(k, t) is the triangle
                                             ! across the edge from corner k to corner mod(k, 3) + 1,
                                             ! 0 on the convex hull
    integer, allocatable :: hull(:)          ! convex-hull points, counter-clockwise (all collinear:
                                             ! the distinct points in order along the line)
    integer, allocatable :: vertex_of(:)     ! (n): the point each point was merged into (itself,
                                             ! or the first exact duplicate of it)
  end type

  public :: sweepcircle_delaunay, sweepcircle_check, sweepcircle_reason
  public :: sweepcircle_triangulate, sweepcircle_triangulation_free, sweepcircle_verify, &
            sweepcircle_verify_numbered, sweepcircle_verify_triangulation, &
            sweepcircle_options_default, sweepcircle_triangulation_stats
  public :: sweepcircle_arrays, sweepcircle_message, sweepcircle_version_string

  ! call sweepcircle_delaunay(x, y, mesh [, status] [, message] [, bad_point] [, options] [, stats])
  ! call sweepcircle_delaunay(xy, mesh, ...)              with xy(2, n)
  ! The Delaunay triangulation of the points (x(i), y(i)) (of their convex hull). status: an
  ! SWEEPCIRCLE_* code (without it, a failure stops the program with the message); bad_point:
  ! the first point with a NaN or infinite coordinate (0 if none); stats: asks for and returns
  ! the run's statistics; message: a character variable of any length (longer messages are cut).
  ! Fewer than 3 distinct or only collinear points give no triangles.
  interface sweepcircle_delaunay
    module procedure delaunay_x_y, delaunay_xy
  end interface

  ! call sweepcircle_check(x, y, mesh, status [, message] [, violations])   (or xy(2, n))
  ! Checks exactly that mesh%triangles is the Delaunay triangulation of the points: status
  ! SWEEPCIRCLE_OK, or SWEEPCIRCLE_NOT_DELAUNAY with the violations named by 1-based numbers.
  interface sweepcircle_check
    module procedure check_x_y, check_xy
  end interface

  interface
    ! xy(2, n): x and y of each point. options and error may be left out (NULL in C).
    function sweepcircle_triangulate(xy, n, options, out, error) result(status) &
        bind(c, name="sweepcircle_triangulate")
      import :: c_double, c_size_t, c_int, sweepcircle_options, sweepcircle_triangulation, &
                sweepcircle_error
      real(c_double), intent(in) :: xy(*)
      integer(c_size_t), value :: n
      type(sweepcircle_options), intent(in), optional :: options
      type(sweepcircle_triangulation), intent(inout) :: out
      type(sweepcircle_error), intent(inout), optional :: error
      integer(c_int) :: status
    end function

    subroutine sweepcircle_triangulation_free(t) bind(c, name="sweepcircle_triangulation_free")
      import :: sweepcircle_triangulation
      type(sweepcircle_triangulation), intent(inout) :: t
    end subroutine

    ! triangles(3 * num_triangles), halfedges(3 * num_triangles) or left out: 0-based indices.
    function sweepcircle_verify(xy, n, triangles, num_triangles, halfedges, error) result(status) &
        bind(c, name="sweepcircle_verify")
      import :: c_double, c_size_t, c_int, c_int32_t, sweepcircle_error
      real(c_double), intent(in) :: xy(*)
      integer(c_size_t), value :: n
      integer(c_int32_t), intent(in) :: triangles(*)
      integer(c_size_t), value :: num_triangles
      integer(c_int32_t), intent(in), optional :: halfedges(*)
      type(sweepcircle_error), intent(inout), optional :: error
      integer(c_int) :: status
    end function

    ! triangles(3 * num_triangles): point numbers counted from first_index (0 or 1).
    function sweepcircle_verify_numbered(xy, n, triangles, num_triangles, first_index, error) &
        result(status) bind(c, name="sweepcircle_verify_numbered")
      import :: c_double, c_size_t, c_int, c_int32_t, sweepcircle_error
      real(c_double), intent(in) :: xy(*)
      integer(c_size_t), value :: n
      integer(c_int32_t), intent(in) :: triangles(*)
      integer(c_size_t), value :: num_triangles
      integer(c_int), value :: first_index
      type(sweepcircle_error), intent(inout), optional :: error
      integer(c_int) :: status
    end function

    function sweepcircle_triangulation_stats(t, stats, error) result(status) &
        bind(c, name="sweepcircle_triangulation_stats")
      import :: c_int, sweepcircle_triangulation, sweepcircle_stats, sweepcircle_error
      type(sweepcircle_triangulation), intent(in) :: t
      type(sweepcircle_stats), intent(out) :: stats
      type(sweepcircle_error), intent(inout), optional :: error
      integer(c_int) :: status
    end function

    function sweepcircle_verify_triangulation(xy, n, t, error) result(status) &
        bind(c, name="sweepcircle_verify_triangulation")
      import :: c_double, c_size_t, c_int, sweepcircle_triangulation, sweepcircle_error
      real(c_double), intent(in) :: xy(*)
      integer(c_size_t), value :: n
      type(sweepcircle_triangulation), intent(in) :: t
      type(sweepcircle_error), intent(inout), optional :: error
      integer(c_int) :: status
    end function

    subroutine sweepcircle_options_default(options) bind(c, name="sweepcircle_options_default")
      import :: sweepcircle_options
      type(sweepcircle_options), intent(out) :: options
    end subroutine

    function c_sweepcircle_version() result(p) bind(c, name="sweepcircle_version")
      import :: c_ptr
      type(c_ptr) :: p
    end function
  end interface

contains

  ! Views of the library-owned arrays (valid until sweepcircle_triangulation_free). Each pointer
  ! is disassociated when its array is empty.
  subroutine sweepcircle_arrays(t, triangles, halfedges, hull, vertex_of)
    type(sweepcircle_triangulation), intent(in) :: t
    integer(c_int32_t), pointer, intent(out), optional :: triangles(:), halfedges(:), hull(:), &
                                                          vertex_of(:)
    if (present(triangles)) call view(t%triangles, 3 * t%num_triangles, triangles)
    if (present(halfedges)) call view(t%halfedges, 3 * t%num_triangles, halfedges)
    if (present(hull)) call view(t%hull, t%num_hull, hull)
    if (present(vertex_of)) call view(t%vertex_of, t%num_points, vertex_of)
  end subroutine

  subroutine view(p, n, a)
    type(c_ptr), intent(in) :: p
    integer(c_size_t), intent(in) :: n
    integer(c_int32_t), pointer, intent(out) :: a(:)
    if (n > 0 .and. c_associated(p)) then
      call c_f_pointer(p, a, [n])
    else
      nullify(a)
    end if
  end subroutine

  ! A NUL-terminated C character array as a Fortran string.
  function from_c(chars) result(text)
    character(kind=c_char), intent(in) :: chars(:)
    character(len=:), allocatable :: text
    integer :: i, length
    length = 0
    do while (length < size(chars))
      if (chars(length + 1) == c_null_char) exit
      length = length + 1
    end do
    allocate(character(len=length) :: text)
    do i = 1, length
      text(i:i) = chars(i)
    end do
  end function

  ! error%message as a Fortran string (without the C terminator).
  function sweepcircle_message(error) result(text)
    type(sweepcircle_error), intent(in) :: error
    character(len=:), allocatable :: text
    text = from_c(error%message)
  end function

  ! stats%switch_reason as a Fortran string ("" when the algorithm did not switch).
  function sweepcircle_reason(stats) result(text)
    type(sweepcircle_stats), intent(in) :: stats
    character(len=:), allocatable :: text
    text = from_c(stats%switch_reason)
  end function

  subroutine delaunay_x_y(x, y, mesh, status, message, bad_point, options, stats)
    real(c_double), intent(in) :: x(:), y(:)
    type(sweepcircle_mesh), intent(out) :: mesh
    integer, intent(out), optional :: status, bad_point
    character(len=*), intent(out), optional :: message
    type(sweepcircle_options), intent(in), optional :: options
    type(sweepcircle_stats), intent(out), optional :: stats
    real(c_double), allocatable :: xy(:, :)
    if (size(x) /= size(y)) then
      call report(SWEEPCIRCLE_INVALID_ARGUMENT, 'x and y differ in size', 0, status, message, bad_point)
      return
    end if
    allocate(xy(2, size(x)))
    xy(1, :) = x
    xy(2, :) = y
    call delaunay(xy, mesh, status, message, bad_point, options, stats)
  end subroutine

  subroutine delaunay_xy(xy, mesh, status, message, bad_point, options, stats)
    real(c_double), intent(in) :: xy(:, :)
    type(sweepcircle_mesh), intent(out) :: mesh
    integer, intent(out), optional :: status, bad_point
    character(len=*), intent(out), optional :: message
    type(sweepcircle_options), intent(in), optional :: options
    type(sweepcircle_stats), intent(out), optional :: stats
    real(c_double), allocatable :: copy(:, :)
    if (size(xy, 1) /= 2) then
      call report(SWEEPCIRCLE_INVALID_ARGUMENT, 'xy must be xy(2, n)', 0, status, message, bad_point)
      return
    end if
    allocate(copy(2, size(xy, 2)))
    copy(:, :) = xy  ! contiguous, whatever section was passed
    call delaunay(copy, mesh, status, message, bad_point, options, stats)
  end subroutine

  subroutine delaunay(xy, mesh, status, message, bad_point, options, stats)
    real(c_double), intent(in) :: xy(:, :)
    type(sweepcircle_mesh), intent(inout) :: mesh
    integer, intent(out), optional :: status, bad_point
    character(len=*), intent(out), optional :: message
    type(sweepcircle_options), intent(in), optional :: options
    type(sweepcircle_stats), intent(out), optional :: stats
    type(sweepcircle_triangulation) :: t
    type(sweepcircle_options) :: opts
    type(sweepcircle_error) :: err
    integer(c_int32_t), pointer :: triangles(:), halfedges(:), hull(:), vertex_of(:)
    integer(c_int) :: code
    integer :: n, nt, e
    character(len=32) :: number
    n = size(xy, 2)
    call sweepcircle_options_default(opts)
    if (present(options)) opts = options
    if (present(stats)) opts%collect_stats = 1
    code = sweepcircle_triangulate(xy, int(n, c_size_t), opts, t, err)
    if (code == SWEEPCIRCLE_NON_FINITE_INPUT) then
      write (number, '(i0)') err%index + 1
      call report(code, 'point ' // trim(number) // ' has a NaN or infinite coordinate', &
                  int(err%index) + 1, status, message, bad_point)
      return
    else if (code /= SWEEPCIRCLE_OK) then
      call report(code, sweepcircle_message(err), 0, status, message, bad_point)
      return
    end if
    if (present(stats)) code = sweepcircle_triangulation_stats(t, stats, err)
    call sweepcircle_arrays(t, triangles, halfedges, hull, vertex_of)
    nt = int(t%num_triangles)
    mesh%num_points = n
    mesh%num_triangles = nt
    allocate(mesh%triangles(3, nt), mesh%neighbours(3, nt), mesh%hull(int(t%num_hull)), &
             mesh%vertex_of(n))
    if (nt > 0) then
      mesh%triangles = reshape(int(triangles) + 1, [3, nt])
      do e = 1, 3 * nt  ! half-edge e - 1 of the C API lies in triangle (e - 1) / 3
        if (halfedges(e) == SWEEPCIRCLE_NONE) then
          mesh%neighbours(mod(e - 1, 3) + 1, (e - 1) / 3 + 1) = 0
        else
          mesh%neighbours(mod(e - 1, 3) + 1, (e - 1) / 3 + 1) = int(halfedges(e)) / 3 + 1
        end if
      end do
    end if
    if (t%num_hull > 0) mesh%hull = int(hull) + 1
    if (n > 0) mesh%vertex_of = int(vertex_of) + 1
    call sweepcircle_triangulation_free(t)
    call report(SWEEPCIRCLE_OK, '', 0, status, message, bad_point)
  end subroutine

  subroutine check_x_y(x, y, mesh, status, message, violations)
    real(c_double), intent(in) :: x(:), y(:)
    type(sweepcircle_mesh), intent(in) :: mesh
    integer, intent(out) :: status
    character(len=*), intent(out), optional :: message
    integer, intent(out), optional :: violations
    real(c_double), allocatable :: xy(:, :)
    if (size(x) /= size(y)) then
      status = SWEEPCIRCLE_INVALID_ARGUMENT
      if (present(message)) message = 'x and y differ in size'
      if (present(violations)) violations = 0
      return
    end if
    allocate(xy(2, size(x)))
    xy(1, :) = x
    xy(2, :) = y
    call check(xy, mesh, status, message, violations)
  end subroutine

  subroutine check_xy(xy, mesh, status, message, violations)
    real(c_double), intent(in) :: xy(:, :)
    type(sweepcircle_mesh), intent(in) :: mesh
    integer, intent(out) :: status
    character(len=*), intent(out), optional :: message
    integer, intent(out), optional :: violations
    real(c_double), allocatable :: copy(:, :)
    if (size(xy, 1) /= 2) then
      status = SWEEPCIRCLE_INVALID_ARGUMENT
      if (present(message)) message = 'xy must be xy(2, n)'
      if (present(violations)) violations = 0
      return
    end if
    allocate(copy(2, size(xy, 2)))
    copy(:, :) = xy
    call check(copy, mesh, status, message, violations)
  end subroutine

  subroutine check(xy, mesh, status, message, violations)
    real(c_double), intent(in) :: xy(:, :)
    type(sweepcircle_mesh), intent(in) :: mesh
    integer, intent(out) :: status
    character(len=*), intent(out), optional :: message
    integer, intent(out), optional :: violations
    type(sweepcircle_error) :: err
    integer(c_int32_t), allocatable :: triangles(:)
    integer :: nt
    character(len=32) :: number
    nt = 0
    if (allocated(mesh%triangles)) nt = size(mesh%triangles, 2)
    allocate(triangles(3 * nt))
    if (nt > 0) triangles = int(reshape(max(mesh%triangles, 0), [3 * nt]), c_int32_t)
    status = sweepcircle_verify_numbered(xy, int(size(xy, 2), c_size_t), triangles, &
                                         int(nt, c_size_t), 1_c_int, err)
    if (present(violations)) violations = int(err%count)
    if (present(message)) then
      if (status == SWEEPCIRCLE_NON_FINITE_INPUT) then
        write (number, '(i0)') err%index + 1
        message = 'point ' // trim(number) // ' has a NaN or infinite coordinate'
      else
        message = sweepcircle_message(err)
      end if
    end if
  end subroutine

  ! Hands a result to the caller: status and message when asked for, else a failure stops.
  subroutine report(code, text, point, status, message, bad_point)
    integer(c_int), intent(in) :: code
    character(len=*), intent(in) :: text
    integer, intent(in) :: point
    integer, intent(out), optional :: status, bad_point
    character(len=*), intent(out), optional :: message
    if (present(status)) status = code
    if (present(message)) message = text
    if (present(bad_point)) bad_point = point
    if (code /= SWEEPCIRCLE_OK .and. .not. present(status)) error stop 'sweepcircle_delaunay: ' // text
  end subroutine

  function sweepcircle_version_string() result(text)
    character(len=:), allocatable :: text
    character(kind=c_char), pointer :: chars(:)
    integer :: length, i
    call c_f_pointer(c_sweepcircle_version(), chars, [32])
    length = 0
    do while (length < 32)
      if (chars(length + 1) == c_null_char) exit
      length = length + 1
    end do
    allocate(character(len=length) :: text)
    do i = 1, length
      text(i:i) = chars(i)
    end do
  end function

end module sweepcircle

! The constrained Delaunay triangulation (<sweepcircle/sweepcircle_constrained.h>): points plus
! segments (segments(2, m), 0-based point indices), holes and regions; the same conventions.
module sweepcircle_constrained
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_size_t, c_double, c_ptr, c_null_ptr, &
                                         c_associated, c_f_pointer
  use sweepcircle, only: sweepcircle_error
  implicit none
  private

  integer(c_int), parameter, public :: SWEEPCIRCLE_SEGMENTS_CROSS = 20
  integer(c_int), parameter, public :: SWEEPCIRCLE_BAD_SEGMENT = 21
  integer(c_int), parameter, public :: SWEEPCIRCLE_NOT_CONSTRAINED_DELAUNAY = 22
  integer(c_int), parameter, public :: SWEEPCIRCLE_DOMAIN_CONVEX_HULL = 0
  integer(c_int), parameter, public :: SWEEPCIRCLE_DOMAIN_REMOVE_EXTERIOR = 1
  integer(c_int), parameter, public :: SWEEPCIRCLE_DOMAIN_EVEN_ODD = 2
  integer(c_int), parameter, public :: SWEEPCIRCLE_CROSSINGS_REJECT = 0
  integer(c_int), parameter, public :: SWEEPCIRCLE_CROSSINGS_SPLIT = 1

  ! holes: c_loc of real(c_double) :: h(2, num_holes); regions: c_loc of r(4, num_regions)
  ! (x, y, attribute, maximum area).
  type, bind(c), public :: sweepcircle_cdt_options
    integer(c_int) :: domain = SWEEPCIRCLE_DOMAIN_CONVEX_HULL
    type(c_ptr) :: holes = c_null_ptr
    integer(c_size_t) :: num_holes = 0
    type(c_ptr) :: regions = c_null_ptr
    integer(c_size_t) :: num_regions = 0
    integer(c_int) :: crossings = SWEEPCIRCLE_CROSSINGS_REJECT
  end type

  ! Release with sweepcircle_cdt_free; read the arrays with sweepcircle_cdt_arrays.
  type, bind(c), public :: sweepcircle_cdt
    integer(c_size_t) :: num_points = 0
    integer(c_size_t) :: num_vertices = 0
    type(c_ptr) :: vertices
    integer(c_size_t) :: num_triangles = 0
    type(c_ptr) :: triangles
    type(c_ptr) :: halfedges
    type(c_ptr) :: segment_of
    type(c_ptr) :: region
    integer(c_size_t) :: num_hull = 0
    type(c_ptr) :: hull
    type(c_ptr) :: vertex_of
    type(c_ptr) :: internal_
  end type

  public :: sweepcircle_triangulate_constrained, sweepcircle_cdt_free, sweepcircle_verify_constrained, &
            sweepcircle_cdt_arrays

  interface
    function sweepcircle_triangulate_constrained(xy, n, segments, m, options, out, error) result(status) &
        bind(c, name="sweepcircle_triangulate_constrained")
      import :: c_double, c_size_t, c_int, c_int32_t, sweepcircle_cdt_options, sweepcircle_cdt, &
                sweepcircle_error
      real(c_double), intent(in) :: xy(*)
      integer(c_size_t), value :: n
      integer(c_int32_t), intent(in) :: segments(*)
      integer(c_size_t), value :: m
      type(sweepcircle_cdt_options), intent(in), optional :: options
      type(sweepcircle_cdt), intent(inout) :: out
      type(sweepcircle_error), intent(inout), optional :: error
      integer(c_int) :: status
    end function

    subroutine sweepcircle_cdt_free(t) bind(c, name="sweepcircle_cdt_free")
      import :: sweepcircle_cdt
      type(sweepcircle_cdt), intent(inout) :: t
    end subroutine

    function sweepcircle_verify_constrained(t, segments, m, options, error) result(status) &
        bind(c, name="sweepcircle_verify_constrained")
      import :: c_size_t, c_int, c_int32_t, sweepcircle_cdt_options, sweepcircle_cdt, sweepcircle_error
      type(sweepcircle_cdt), intent(in) :: t
      integer(c_int32_t), intent(in) :: segments(*)
      integer(c_size_t), value :: m
      type(sweepcircle_cdt_options), intent(in), optional :: options
      type(sweepcircle_error), intent(inout), optional :: error
      integer(c_int) :: status
    end function
  end interface

contains

  ! Views of the library-owned arrays (valid until sweepcircle_cdt_free); disassociated when empty.
  subroutine sweepcircle_cdt_arrays(t, vertices, triangles, halfedges, segment_of, region)
    type(sweepcircle_cdt), intent(in) :: t
    real(c_double), pointer, intent(out), optional :: vertices(:, :)
    integer(c_int32_t), pointer, intent(out), optional :: triangles(:), halfedges(:), segment_of(:), &
                                                          region(:)
    if (present(vertices)) then
      if (t%num_vertices > 0 .and. c_associated(t%vertices)) then
        call c_f_pointer(t%vertices, vertices, [2_c_size_t, t%num_vertices])
      else
        nullify(vertices)
      end if
    end if
    if (present(triangles)) call view(t%triangles, 3 * t%num_triangles, triangles)
    if (present(halfedges)) call view(t%halfedges, 3 * t%num_triangles, halfedges)
    if (present(segment_of)) call view(t%segment_of, 3 * t%num_triangles, segment_of)
    if (present(region)) call view(t%region, t%num_triangles, region)
  end subroutine

  subroutine view(p, n, a)
    type(c_ptr), intent(in) :: p
    integer(c_size_t), intent(in) :: n
    integer(c_int32_t), pointer, intent(out) :: a(:)
    if (n > 0 .and. c_associated(p)) then
      call c_f_pointer(p, a, [n])
    else
      nullify(a)
    end if
  end subroutine

end module sweepcircle_constrained
