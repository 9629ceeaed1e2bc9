// gig::sdp::SingleThreadedBlas: runs OpenBLAS with one thread for its
// lifetime (a no-op with another BLAS). Debian's OpenBLAS is multi-threaded
// and makes the small dense solves gig does slower on few cores.
#pragma once

namespace gig::sdp {

class SingleThreadedBlas {
 public:
  SingleThreadedBlas();
  ~SingleThreadedBlas();
  SingleThreadedBlas(const SingleThreadedBlas&) = delete;
  SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;

 private:
  int previous_ = 1;
};

}  // namespace gig::sdp
