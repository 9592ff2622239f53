#include "support/ftz_driver.h"

#include <dlfcn.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "cl/opencl.h"

namespace gcstream::test {
namespace {

// The raw value of each argument set on each kernel (set before or during emulation).
using ArgValues = std::map<cl_uint, std::vector<unsigned char>>;

struct State {
  bool active = false;
  std::map<cl_kernel, ArgValues> args;
  FtzDriverReport report;
};

State& state() {
  static State s;
  return s;
}

template <class F>
F real(const char* name) {
  void* f = dlsym(RTLD_NEXT, name);
  if (!f) throw std::runtime_error(std::string("FtzDriverEmulation: no real ") + name + " to forward to");
  return reinterpret_cast<F>(f);
}

// "float", "float2" ... "float16", optionally a pointer to one.
bool is_float_type(std::string type, bool& pointer) {
  while (!type.empty() && (type.back() == ' ' || type.back() == '\0')) type.pop_back();
  pointer = !type.empty() && type.back() == '*';
  if (pointer) type.pop_back();
  if (type.rfind("float", 0) != 0) return false;
  const std::string width = type.substr(5);
  return width.empty() || width == "2" || width == "3" || width == "4" || width == "8" || width == "16";
}

std::string arg_text(cl_kernel k, cl_uint index, cl_kernel_arg_info what) {
  std::size_t size = 0;
  if (clGetKernelArgInfo(k, index, what, 0, nullptr, &size) != CL_SUCCESS) return {};
  std::string s(size, '\0');
  if (clGetKernelArgInfo(k, index, what, size, s.data(), nullptr) != CL_SUCCESS) return {};
  return s.c_str();
}

std::string kernel_name(cl_kernel k) {
  std::size_t size = 0;
  clGetKernelInfo(k, CL_KERNEL_FUNCTION_NAME, 0, nullptr, &size);
  std::string s(size, '\0');
  clGetKernelInfo(k, CL_KERNEL_FUNCTION_NAME, size, s.data(), nullptr);
  return s.c_str();
}

void count_changes(cl_kernel k, cl_uint index, const char* how, const std::string& type, std::size_t changed) {
  if (changed == 0) return;
  state().report.changed[kernel_name(k) + " " + how + " " + arg_text(k, index, CL_KERNEL_ARG_NAME) + " (" + type +
                         ")"] += changed;
}

// Passes a float buffer through flush_float_bits (blocking, on the launch's queue).
void flush_buffer(cl_command_queue queue, cl_mem buffer, cl_kernel k, cl_uint index, const char* how,
                  const std::string& type) {
  std::size_t bytes = 0;
  if (clGetMemObjectInfo(buffer, CL_MEM_SIZE, sizeof bytes, &bytes, nullptr) != CL_SUCCESS) return;
  std::vector<std::uint32_t> words(bytes / sizeof(std::uint32_t));
  if (words.empty()) return;
  const std::size_t used = words.size() * sizeof(std::uint32_t);
  if (clEnqueueReadBuffer(queue, buffer, CL_TRUE, 0, used, words.data(), 0, nullptr, nullptr) != CL_SUCCESS)
    throw std::runtime_error("FtzDriverEmulation: cannot read a float buffer of " + kernel_name(k));
  const std::size_t changed = flush_float_bits(words.data(), words.size());
  if (changed && clEnqueueWriteBuffer(queue, buffer, CL_TRUE, 0, used, words.data(), 0, nullptr, nullptr) != CL_SUCCESS)
    throw std::runtime_error("FtzDriverEmulation: cannot write a float buffer of " + kernel_name(k));
  if (how) count_changes(k, index, how, type, changed);
}

// One launch's float arguments: buffers flushed in memory, scalars re-set flushed.
// Before the launch (its loads) every float buffer is flushed, but only const ones are
// counted (the others may hold stale memory that the kernel overwrites); after it
// (its stores), the non-const ones.
void flush_float_arguments(cl_command_queue queue, cl_kernel k, bool before) {
  auto& st = state();
  cl_uint n_args = 0;
  if (clGetKernelInfo(k, CL_KERNEL_NUM_ARGS, sizeof n_args, &n_args, nullptr) != CL_SUCCESS) return;
  for (cl_uint i = 0; i < n_args; ++i) {
    cl_kernel_arg_address_qualifier address = 0;
    if (clGetKernelArgInfo(k, i, CL_KERNEL_ARG_ADDRESS_QUALIFIER, sizeof address, &address, nullptr) != CL_SUCCESS) {
      if (before) ++st.report.kernels_without_info;
      return;
    }
    const std::string type = arg_text(k, i, CL_KERNEL_ARG_TYPE_NAME);
    bool pointer = false;
    if (!is_float_type(type, pointer)) continue;
    auto value = st.args[k].find(i);
    if (value == st.args[k].end()) continue;
    if (before) ++st.report.float_arguments;
    if (pointer && address == CL_KERNEL_ARG_ADDRESS_GLOBAL && value->second.size() == sizeof(cl_mem)) {
      cl_mem buffer = nullptr;
      std::memcpy(&buffer, value->second.data(), sizeof buffer);
      cl_kernel_arg_type_qualifier qualifier = 0;
      clGetKernelArgInfo(k, i, CL_KERNEL_ARG_TYPE_QUALIFIER, sizeof qualifier, &qualifier, nullptr);
      const bool input = qualifier & CL_KERNEL_ARG_TYPE_CONST;
      const char* counted_as = before ? (input ? "loaded" : nullptr) : "stored";
      if (buffer && (before || !input)) flush_buffer(queue, buffer, k, i, counted_as, type);
    } else if (!pointer && address == CL_KERNEL_ARG_ADDRESS_PRIVATE && before) {
      std::vector<std::uint32_t> words(value->second.size() / sizeof(std::uint32_t));
      std::memcpy(words.data(), value->second.data(), words.size() * sizeof(std::uint32_t));
      const std::size_t changed = flush_float_bits(words.data(), words.size());
      if (changed) {
        clSetKernelArg(k, i, value->second.size(), words.data());
        count_changes(k, i, "loaded", type, changed);
      }
    }
  }
}

}  // namespace

std::size_t flush_float_bits(std::uint32_t* words, std::size_t count) {
  std::size_t changed = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t w = words[i], exponent = w & 0x7f800000u, mantissa = w & 0x007fffffu;
    std::uint32_t out = w;
    if (exponent == 0 && mantissa != 0) out = w & 0x80000000u;           // denormal: signed zero
    if (exponent == 0x7f800000u && mantissa != 0) out = 0x7fc00000u;     // NaN: the canonical one
    changed += out != w;
    words[i] = out;
  }
  return changed;
}

std::string FtzDriverReport::summary() const {
  std::string s = std::to_string(launches) + " launches, " + std::to_string(float_arguments) +
                  " float arguments, " + std::to_string(kernels_without_info) + " without argument types";
  for (const auto& [where, n] : changed) s += "; " + where + ": " + std::to_string(n) + " values rewritten";
  return s;
}

FtzDriverEmulation::FtzDriverEmulation() {
  if (state().active) throw std::logic_error("FtzDriverEmulation: one at a time");
  state().active = true;
  state().report = {};
}

FtzDriverEmulation::~FtzDriverEmulation() { state().active = false; }

FtzDriverReport FtzDriverEmulation::report() const { return state().report; }

}  // namespace gcstream::test

// The interposed entry points: the test executable's definitions take precedence over
// libOpenCL's for every caller in the process; each forwards to the real one.
using gcstream::test::state;

cl_int clSetKernelArg(cl_kernel kernel, cl_uint index, size_t size, const void* value) {
  static const auto forward = gcstream::test::real<decltype(&clSetKernelArg)>("clSetKernelArg");
  const cl_int err = forward(kernel, index, size, value);
  if (err == CL_SUCCESS) {
    auto& args = state().args[kernel];
    if (value) {
      const auto* bytes = static_cast<const unsigned char*>(value);
      args[index].assign(bytes, bytes + size);
    } else {
      args.erase(index);  // __local memory
    }
  }
  return err;
}

cl_kernel clCreateKernel(cl_program program, const char* name, cl_int* err) {
  static const auto forward = gcstream::test::real<decltype(&clCreateKernel)>("clCreateKernel");
  cl_kernel k = forward(program, name, err);
  if (k) state().args.erase(k);  // a handle of a released kernel, reused
  return k;
}

cl_int clEnqueueNDRangeKernel(cl_command_queue queue, cl_kernel kernel, cl_uint dims, const size_t* offset,
                              const size_t* global, const size_t* local, cl_uint n_wait, const cl_event* wait,
                              cl_event* event) {
  static const auto forward = gcstream::test::real<decltype(&clEnqueueNDRangeKernel)>("clEnqueueNDRangeKernel");
  auto& st = state();
  if (!st.active) return forward(queue, kernel, dims, offset, global, local, n_wait, wait, event);
  if (n_wait > 0 && clWaitForEvents(n_wait, wait) != CL_SUCCESS) return CL_INVALID_EVENT_WAIT_LIST;
  ++st.report.launches;
  gcstream::test::flush_float_arguments(queue, kernel, true);  // the kernel's float loads
  const cl_int err = forward(queue, kernel, dims, offset, global, local, n_wait, wait, event);
  if (err != CL_SUCCESS) return err;
  if (const cl_int done = clFinish(queue); done != CL_SUCCESS) return done;
  gcstream::test::flush_float_arguments(queue, kernel, false);  // its float stores
  return err;
}
