! SPDX-License-Identifier: MIT
! Triangulates the same small mesh as the C++ and C examples with the module's Fortran layer
! (native arrays, default-kind integers, 1-based numbers), prints it and checks it with the
! exact verifier. The printout numbers points and triangles from 0, so that it matches the C and
! C++ examples' line for line (tests/packaging/ci.sh compares them); the mesh itself is 1-based.
program triangulate_mesh
  use, intrinsic :: iso_c_binding, only: c_double
  use sweepcircle
  implicit none

  ! x and y of each point: a 3 x 3 grid, two inner points, and point 5 again (a duplicate).
  real(c_double), parameter :: x(12) = [0d0, 1d0, 2d0, 0d0, 1d0, 2d0, 0d0, 1d0, 2d0, 0.5d0, 1.5d0, 1d0]
  real(c_double), parameter :: y(12) = [0d0, 0d0, 0d0, 1d0, 1d0, 1d0, 2d0, 2d0, 2d0, 0.5d0, 1.25d0, 1d0]
  type(sweepcircle_mesh) :: mesh
  character(len=256) :: message
  integer :: status, i

  call sweepcircle_delaunay(x, y, mesh, status, message)
  if (status /= SWEEPCIRCLE_OK) then
    write (*, '(a)') 'triangulate failed: ' // trim(message)
    stop 1
  end if

  write (*, '(i0,a,i0,a,i0,a)') mesh%num_points, ' points, ', mesh%num_triangles, ' triangles, ', &
      size(mesh%hull), ' hull vertices'
  do i = 1, mesh%num_triangles
    write (*, '(a,i0,a,3(1x,i0))') 'triangle ', i - 1, ':', mesh%triangles(:, i) - 1
  end do
  write (*, '(a)', advance='no') 'hull:'
  do i = 1, size(mesh%hull)
    write (*, '(1x,i0)', advance='no') mesh%hull(i) - 1
  end do
  write (*, '()')
  do i = 1, mesh%num_points
    if (mesh%vertex_of(i) /= i) write (*, '(a,i0,a,i0)') 'point ', i - 1, ' merged into ', mesh%vertex_of(i) - 1
  end do

  call sweepcircle_check(x, y, mesh, status, message)
  if (status /= SWEEPCIRCLE_OK) then
    write (*, '(a)') 'verify failed: ' // trim(message)
    stop 1
  end if
  write (*, '(a)') 'verify: ok'
end program triangulate_mesh
