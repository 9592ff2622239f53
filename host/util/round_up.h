#pragma once
#include <cstddef>

namespace gcstream {

// n rounded up to a multiple of m (m > 0): a kernel's global size from its item count
// and work-group size.
inline std::size_t round_up(std::size_t n, std::size_t m) { return (n + m - 1) / m * m; }

}  // namespace gcstream
