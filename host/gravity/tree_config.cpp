#include "gravity/tree_config.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cl/kernel_profile.h"

namespace gcstream {

TreeConfig TreeConfig::resolved(const cl::DeviceInfo& device) const {
  TreeConfig c = *this;
  if (!(c.theta >= 0.0 && c.theta <= 1.0))
    throw std::invalid_argument("tree theta must lie in [0, 1] (0 opens every cell), not " + std::to_string(c.theta));
  if (c.leaf_size < 1 || c.leaf_size > 256)
    throw std::invalid_argument("tree leaf size must lie in [1, 256], not " + std::to_string(c.leaf_size));
  if (!(c.soft_open >= 0.0 && std::isfinite(c.soft_open)))
    throw std::invalid_argument("tree soft_open must be finite and >= 0");
  if (c.opening != "geometric" && c.opening != "relative")
    throw std::invalid_argument("tree opening must be geometric or relative, not '" + c.opening + "'");
  if (!(c.alpha > 0.0 && std::isfinite(c.alpha)))
    throw std::invalid_argument("tree alpha (the relative opening tolerance) must be finite and > 0, not " +
                                std::to_string(c.alpha));
  const auto table = cl::kernel_profile(device);
  if (c.vector_width == 0) c.vector_width = table.tree_vector_width;
  if (c.group_vectors == 0) c.group_vectors = table.tree_group_vectors;
  if (c.walk_group == 0) c.walk_group = table.tree_walk_group;
  if (c.rsqrt == "auto") c.rsqrt = table.rsqrt;
  if (c.vector_width != 4 && c.vector_width != 8 && c.vector_width != 16)
    throw std::invalid_argument("tree vector width must be 4, 8 or 16, not " + std::to_string(c.vector_width));
  if (c.group_vectors < 1 || c.group_vectors > 8)
    throw std::invalid_argument("tree group_vectors must lie in [1, 8], not " + std::to_string(c.group_vectors));
  if (!cl::is_rsqrt_choice(c.rsqrt))
    throw std::invalid_argument("tree rsqrt must be " + std::string(cl::rsqrt_choices) + ", not " + c.rsqrt);
  if (c.sort_chunks == 0) c.sort_chunks = table.sort_chunks;
  return c;
}

std::string TreeConfig::describe() const {
  char relative[48] = "";
  if (opening == "relative") std::snprintf(relative, sizeof relative, ", relative alpha=%.3g", alpha);
  char buf[240];
  std::snprintf(buf, sizeof buf, "tree(theta=%.3g%s%s, leaf=%u, soft_open=%.3g, group=%ux%u, wg=%u, %s)", theta,
                bmax_opening ? " b_max" : "", relative, leaf_size, soft_open, group_vectors, vector_width, walk_group,
                rsqrt.c_str());
  return buf;
}

}  // namespace gcstream
