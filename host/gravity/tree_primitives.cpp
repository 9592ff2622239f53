#include "gravity/tree_primitives.h"

#include <utility>

#include "cl/error.h"
#include "cl/kernel_profile.h"

namespace gcstream {

TreePrimitives::TreePrimitives(std::shared_ptr<cl::Runtime> rt, unsigned sort_chunks)
    : rt_(std::move(rt)), chunks_(sort_chunks) {
  // One work group scans: a single item on CPUs (one task), many on GPUs.
  const auto table = cl::kernel_profile(rt_->info());
  scan_wgs_ = table.scan_group;
  single_item_groups_ = table.single_item_groups;
  build_kernels();
  // The scan's group size is compiled in (its local array): fit it to the kernel's limit.
  const std::size_t fits = cl::fit_work_group(scan_, rt_->info(), scan_wgs_);
  if (fits < scan_wgs_) {
    scan_wgs_ = fits;
    build_kernels();
  }
  hist_ = cl::DeviceArray<cl_uint>(*rt_, 256 * std::size_t(chunks_), "radix sort histogram");
  hist_total_ = cl::DeviceArray<cl_uint>(*rt_, 1, "radix sort histogram total");
}

void TreePrimitives::build_kernels() {
  const auto& program = rt_->program({"common.cl", "tree_sort.cl"}, "-DSCAN_WGS=" + std::to_string(scan_wgs_));
  cl::checked("creating the tree sort kernels", [&] {
    histogram_ = ::cl::Kernel(program, "tree_radix_histogram");
    scatter_ = ::cl::Kernel(program, "tree_radix_scatter");
    scan_ = ::cl::Kernel(program, "tree_scan");
  });
}

void TreePrimitives::exclusive_scan(cl::DeviceArray<cl_uint>& data, std::size_t n, cl::DeviceArray<cl_uint>& total) {
  cl::checked("running the tree scan kernel", [&] {
    scan_.setArg(0, static_cast<cl_uint>(n));
    scan_.setArg(1, data.buffer());
    scan_.setArg(2, total.buffer());
    rt_->queue().enqueueNDRangeKernel(scan_, ::cl::NullRange, ::cl::NDRange(scan_wgs_), ::cl::NDRange(scan_wgs_));
  });
}

void TreePrimitives::sort_pairs(cl::DeviceArray<cl_ulong>& keys, cl::DeviceArray<cl_uint>& values, std::size_t n) {
  if (n < 2) return;
  if (keys_tmp_.size() < n) {
    keys_tmp_ = cl::DeviceArray<cl_ulong>(*rt_, n, "radix sort keys");
    values_tmp_ = cl::DeviceArray<cl_uint>(*rt_, n, "radix sort values");
  }
  const cl_uint count = static_cast<cl_uint>(n);
  const cl_uint chunk = static_cast<cl_uint>((n + chunks_ - 1) / chunks_);
  const ::cl::NDRange global(chunks_);
  const ::cl::NDRange local = single_item_groups_ ? ::cl::NDRange(1) : ::cl::NullRange;
  cl::DeviceArray<cl_ulong>* kin = &keys;
  cl::DeviceArray<cl_ulong>* kout = &keys_tmp_;
  cl::DeviceArray<cl_uint>* vin = &values;
  cl::DeviceArray<cl_uint>* vout = &values_tmp_;
  // Eight passes of eight bits: the result ends in the caller's arrays.
  for (cl_uint shift = 0; shift < 64; shift += 8) {
    cl::checked("running the tree radix sort kernels", [&] {
      histogram_.setArg(0, count);
      histogram_.setArg(1, chunk);
      histogram_.setArg(2, shift);
      histogram_.setArg(3, kin->buffer());
      histogram_.setArg(4, hist_.buffer());
      rt_->queue().enqueueNDRangeKernel(histogram_, ::cl::NullRange, global, local);
    });
    exclusive_scan(hist_, hist_.size(), hist_total_);
    cl::checked("running the tree radix sort kernels", [&] {
      scatter_.setArg(0, count);
      scatter_.setArg(1, chunk);
      scatter_.setArg(2, shift);
      scatter_.setArg(3, kin->buffer());
      scatter_.setArg(4, vin->buffer());
      scatter_.setArg(5, hist_.buffer());
      scatter_.setArg(6, kout->buffer());
      scatter_.setArg(7, vout->buffer());
      rt_->queue().enqueueNDRangeKernel(scatter_, ::cl::NullRange, global, local);
    });
    std::swap(kin, kout);
    std::swap(vin, vout);
  }
}

}  // namespace gcstream
