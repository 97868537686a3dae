! Triangulates the same small mesh as the C++ and C examples through the C API, prints it (with
! the library's 0-based indices, so the output matches theirs) and checks it with the verifier.
program triangulate_mesh
  use, intrinsic :: iso_c_binding, only: c_double, c_int, c_int32_t, c_size_t
  use sweepcircle
  implicit none

  real(c_double), parameter :: xy(2, 12) = reshape([ &
      0.0d0, 0.0d0,  1.0d0, 0.0d0,  2.0d0, 0.0d0,  0.0d0, 1.0d0,  1.0d0, 1.0d0,  2.0d0, 1.0d0, &
      0.0d0, 2.0d0,  1.0d0, 2.0d0,  2.0d0, 2.0d0,  0.5d0, 0.5d0,  1.5d0, 1.25d0, 1.0d0, 1.0d0], &
      [2, 12])  ! the last point repeats point 4 (0-based)
  integer(c_size_t), parameter :: n = size(xy, 2)
  type(sweepcircle_triangulation) :: t
  type(sweepcircle_error) :: err
  integer(c_int32_t), pointer :: triangles(:), hull(:), vertex_of(:)
  integer(c_int) :: status
  integer :: i

  status = sweepcircle_triangulate(xy, n, out=t, error=err)
  if (status /= SWEEPCIRCLE_OK) then
    write (*, '(a)') 'triangulate failed: ' // sweepcircle_message(err)
    stop 1
  end if
  call sweepcircle_arrays(t, triangles=triangles, hull=hull, vertex_of=vertex_of)

  write (*, '(i0,a,i0,a,i0,a)') n, ' points, ', t%num_triangles, ' triangles, ', t%num_hull, &
      ' hull vertices'
  do i = 0, int(t%num_triangles) - 1
    write (*, '(a,i0,a,3(1x,i0))') 'triangle ', i, ':', triangles(3 * i + 1 : 3 * i + 3)
  end do
  write (*, '(a)', advance='no') 'hull:'
  do i = 1, int(t%num_hull)
    write (*, '(1x,i0)', advance='no') hull(i)
  end do
  write (*, '()')
  do i = 1, int(n)
    if (vertex_of(i) /= i - 1) write (*, '(a,i0,a,i0)') 'point ', i - 1, ' merged into ', vertex_of(i)
  end do

  status = sweepcircle_verify_triangulation(xy, n, t, err)
  call sweepcircle_triangulation_free(t)
  if (status /= SWEEPCIRCLE_OK) then
    write (*, '(a)') 'verify failed: ' // sweepcircle_message(err)
    stop 1
  end if
  write (*, '(a)') 'verify: ok'
end program triangulate_mesh
