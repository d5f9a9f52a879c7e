// SIMD kernel (avx2) of the fast detector's classification; see mask_classify.hpp.
#include "mask_classify.hpp"
