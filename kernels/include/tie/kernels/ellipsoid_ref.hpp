#pragma once
// A reference to one member ellipsoid of the library, as the membership kernel takes them
// (membership.hpp). Apart from the kernel so that the vector sources can name it without the
// kernel's threading header.
namespace tie::kernels {

struct EllipsoidRef {
  bool forward = false;  // forward(k) or backward(k) of the library
  int k = 0;
  int member = 0;
};

}  // namespace tie::kernels
