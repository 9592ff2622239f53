#pragma once
#include <cstddef>
#include <memory>

#include "cl/device_array.h"
#include "cl/runtime.h"

namespace gcstream {

// Device sort and scan for the tree build (kernels/tree_sort.cl).
//
// Why not Boost.Compute: its sort_by_key works on PoCL but took 10.6 ms for 1.43e5
// (ulong, uint) pairs and 120 ms for 1.34e6 on the 2-core CPU, plus 1.2-1.8 s of
// kernel compilation in every process (its offline cache needs Boost.Filesystem).
// This chunked radix sort (one work item per contiguous chunk, private histograms)
// is a few times faster there, shares the engine's binary cache and runs unchanged
// on GPUs (where a work-group radix sort would be the next step).
class TreePrimitives {
 public:
  TreePrimitives(std::shared_ptr<cl::Runtime> rt, unsigned sort_chunks);

  // Sorts keys[0, n) ascending, stably, carrying values; both arrays hold the result.
  void sort_pairs(cl::DeviceArray<cl_ulong>& keys, cl::DeviceArray<cl_uint>& values, std::size_t n);

  // In-place exclusive scan of data[0, n); the sum goes to total[0] (on the device).
  void exclusive_scan(cl::DeviceArray<cl_uint>& data, std::size_t n, cl::DeviceArray<cl_uint>& total);

 private:
  std::shared_ptr<cl::Runtime> rt_;
  void build_kernels();

  unsigned chunks_;
  std::size_t scan_wgs_;
  bool single_item_groups_;
  ::cl::Kernel histogram_, scatter_, scan_;
  cl::DeviceArray<cl_ulong> keys_tmp_;
  cl::DeviceArray<cl_uint> values_tmp_, hist_, hist_total_;
};

}  // namespace gcstream
