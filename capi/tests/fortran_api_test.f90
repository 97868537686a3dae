! SPDX-License-Identifier: MIT
! The Fortran layer of the sweepcircle module: native arrays, default-kind integers, 1-based
! numbers in the mesh and in every message. Exit status 0 = pass.
program fortran_api_test
  use, intrinsic :: iso_c_binding, only: c_double, c_int32_t, c_size_t
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
  use sweepcircle
  use sweepcircle_constrained
  implicit none

  ! A 3 x 3 grid, two inner points, and point 5 again (a duplicate): 12 triangles, hull of 8.
  real(c_double) :: x(12) = [0d0, 1d0, 2d0, 0d0, 1d0, 2d0, 0d0, 1d0, 2d0, 0.5d0, 1.5d0, 1d0]
  real(c_double) :: y(12) = [0d0, 0d0, 0d0, 1d0, 1d0, 1d0, 2d0, 2d0, 2d0, 0.5d0, 1.25d0, 1d0]
  real(c_double) :: xy(2, 12)
  type(sweepcircle_mesh) :: mesh, mesh2
  type(sweepcircle_stats) :: stats
  character(len=300) :: message  ! as long as you like; longer messages are cut
  integer :: status, bad, t, k, nb, failures, violations
  ! Two crossing diagonals of a square, split where they cross (the C-level constrained call).
  real(c_double) :: square(8) = [0d0, 0d0, 2d0, 2d0, 0d0, 2d0, 2d0, 0d0]
  integer(c_int32_t) :: diagonals(4) = [0, 1, 2, 3]
  type(sweepcircle_cdt_options) :: cdt_options
  type(sweepcircle_cdt) :: cdt
  real(c_double), pointer :: vertices(:, :)

  failures = 0
  call sweepcircle_delaunay(x, y, mesh, status, message, stats=stats)
  call expect(status == SWEEPCIRCLE_OK, 'triangulate: ' // trim(message))
  call expect(mesh%num_points == 12 .and. mesh%num_triangles == 12, 'counts')
  call expect(size(mesh%triangles, 1) == 3 .and. size(mesh%triangles, 2) == 12, 'triangles(3, 12)')
  call expect(minval(mesh%triangles) >= 1 .and. maxval(mesh%triangles) <= 11, '1-based vertices, no duplicate')
  call expect(size(mesh%hull) == 8 .and. minval(mesh%hull) >= 1, '1-based hull of 8')
  call expect(mesh%vertex_of(12) == 5 .and. mesh%vertex_of(1) == 1, 'duplicate 12 merged into 5')
  call expect(stats%sites == 11 .and. stats%incircle_tests > 0, 'statistics')
  ! neighbours: 0 on the hull (8 edges), else symmetric.
  call expect(count(mesh%neighbours == 0) == 8, '8 hull edges')
  do t = 1, mesh%num_triangles
    do k = 1, 3
      nb = mesh%neighbours(k, t)
      if (nb /= 0) call expect(any(mesh%neighbours(:, nb) == t), 'neighbours symmetric')
    end do
  end do

  xy(1, :) = x
  xy(2, :) = y
  call sweepcircle_delaunay(xy, mesh2)  ! no status: a failure would stop the program
  call expect(all(mesh2%triangles == mesh%triangles) .and. all(mesh2%hull == mesh%hull), 'xy(2, n) = x, y')

  call sweepcircle_check(x, y, mesh, status, message)
  call expect(status == SWEEPCIRCLE_OK, 'check: ' // trim(message))
  mesh2 = mesh
  mesh2%triangles([2, 3], 1) = mesh%triangles([3, 2], 1)  ! triangle 1 clockwise
  call sweepcircle_check(xy, mesh2, status, message, violations)
  call expect(status == SWEEPCIRCLE_NOT_DELAUNAY .and. violations > 0, 'a clockwise triangle is found')
  call expect(index(message, '(numbered from 1)') > 0, 'check message 1-based: ' // trim(message))
  call expect(index(message, 'clockwise_triangle involving 1') > 0, 'names triangle 1: ' // trim(message))

  y(3) = ieee_value(y(3), ieee_quiet_nan)
  call sweepcircle_delaunay(x, y, mesh, status, message, bad)
  call expect(status == SWEEPCIRCLE_NON_FINITE_INPUT .and. bad == 3, 'NaN at point 3')
  call expect(message == 'point 3 has a NaN or infinite coordinate', 'NaN message: ' // trim(message))
  call expect(mesh%num_triangles == 0, 'nothing after a failure')
  call sweepcircle_delaunay(x(1:3), y(1:2), mesh, status, message)
  call expect(status == SWEEPCIRCLE_INVALID_ARGUMENT, 'x and y of different sizes')

  cdt_options%crossings = SWEEPCIRCLE_CROSSINGS_SPLIT
  status = sweepcircle_triangulate_constrained(square, 4_c_size_t, diagonals, 2_c_size_t, cdt_options, cdt)
  call expect(status == SWEEPCIRCLE_OK, 'split crossings')
  call expect(cdt%num_vertices == 5 .and. cdt%num_triangles == 4, 'the crossing added: 5 vertices, 4 triangles')
  call sweepcircle_cdt_arrays(cdt, vertices=vertices)
  call expect(all(vertices(:, 5) == [1d0, 1d0]), 'the crossing at (1, 1)')
  call expect(sweepcircle_verify_constrained(cdt, diagonals, 2_c_size_t, cdt_options) == SWEEPCIRCLE_OK, &
              'split result verifies')
  call sweepcircle_cdt_free(cdt)
  cdt_options%crossings = SWEEPCIRCLE_CROSSINGS_REJECT
  status = sweepcircle_triangulate_constrained(square, 4_c_size_t, diagonals, 2_c_size_t, cdt_options, cdt)
  call expect(status == SWEEPCIRCLE_SEGMENTS_CROSS, 'crossings rejected by default')

  if (failures > 0) error stop 'fortran_api_test: failures'
  write (*, '(a)') 'fortran_api_test: all checks passed'

contains

  subroutine expect(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      write (*, '(a)') 'CHECK failed: ' // what
      failures = failures + 1
    end if
  end subroutine

end program fortran_api_test
