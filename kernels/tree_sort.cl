// Stable LSD radix sort of (ulong key, uint value) pairs, 8 bits per pass, and an
// exclusive scan, written for both CPU and GPU OpenCL devices.
//
// Each work item owns one contiguous chunk of the input (C chunks in all, the global
// size): it counts its digits (histogram), the counts are scanned digit-major
// (hist[d * C + c]) so that every (digit, chunk) pair gets its output offset, and the
// item scatters its chunk in order (stable). On PoCL one item per chunk is one task of
// the thread pool with a private histogram; this beat Boost.Compute's sort_by_key by
// ~4x on the 2-core CPU (see tree_solver.h).

#ifndef SCAN_WGS
#define SCAN_WGS 1
#endif

__kernel void tree_radix_histogram(const uint n, const uint chunk, const uint shift, __global const ulong* keys,
                                   __global uint* hist) {
  const uint c = get_global_id(0), n_chunks = get_global_size(0);
  uint h[256];
  for (uint d = 0; d < 256; ++d) h[d] = 0;
  const uint b = min(n, c * chunk), e = min(n, b + chunk);
  for (uint i = b; i < e; ++i) ++h[(uint)(keys[i] >> shift) & 255u];
  for (uint d = 0; d < 256; ++d) hist[d * n_chunks + c] = h[d];
}

__kernel void tree_radix_scatter(const uint n, const uint chunk, const uint shift, __global const ulong* keys_in,
                                 __global const uint* values_in, __global const uint* offsets,
                                 __global ulong* keys_out, __global uint* values_out) {
  const uint c = get_global_id(0), n_chunks = get_global_size(0);
  uint at[256];
  for (uint d = 0; d < 256; ++d) at[d] = offsets[d * n_chunks + c];
  const uint b = min(n, c * chunk), e = min(n, b + chunk);
  for (uint i = b; i < e; ++i) {
    const ulong k = keys_in[i];
    const uint slot = at[(uint)(k >> shift) & 255u]++;
    keys_out[slot] = k;
    values_out[slot] = values_in[i];
  }
}

// In-place exclusive scan of data[0, n) by one work group of SCAN_WGS items (each
// scans a contiguous chunk); the sum of all entries goes to *total.
__kernel void tree_scan(const uint n, __global uint* data, __global uint* total) {
  __local uint sums[SCAN_WGS];
  const uint t = get_local_id(0);
  const uint chunk = (n + SCAN_WGS - 1) / SCAN_WGS;
  const uint b = min(n, t * chunk), e = min(n, b + chunk);
  uint s = 0;
  for (uint i = b; i < e; ++i) s += data[i];
  sums[t] = s;
  barrier(CLK_LOCAL_MEM_FENCE);
  if (t == 0) {
    uint run = 0;
    for (uint k = 0; k < SCAN_WGS; ++k) {
      const uint v = sums[k];
      sums[k] = run;
      run += v;
    }
    *total = run;
  }
  barrier(CLK_LOCAL_MEM_FENCE);
  uint run = sums[t];
  for (uint i = b; i < e; ++i) {
    const uint v = data[i];
    data[i] = run;
    run += v;
  }
}
