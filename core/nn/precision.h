// The arithmetic of the networks' matrix products (nn.precision): fp32 throughout, or
// mixed precision as torch.autocast on CPU: bf16 inputs, fp32 accumulation and output,
// while the parameters, their gradients and Adam's state stay fp32 (the master copy).
//
// bf16 runs on a matrix unit through oneDNN (gemm.h): Intel AMX (amx_tile + amx_bf16,
// enabled by the OS). avx512_bf16 alone (AMD Zen 4, Intel Cooper Lake) is not enough: on
// this project's Xeon, oneDNN 2.6 limited to avx512_core_bf16 ran the 128x512 by 512x256
// product at 15.3 GFLOP/s against Eigen fp32's 14.4 in the same run (1.06x, before the
// conversions to bf16), while AMX ran it at 92-128: bf16 without AMX would only lose
// precision. So `auto` takes bf16 exactly where AMX is usable, and `bf16` is refused
// elsewhere, naming what is missing.
//
// The CPU's features are detected at run time (cpuid, xgetbv and the Linux permission
// for AMX tile data), never at compile time: the same build runs on CPUs without AMX.
// resolve_precision() takes the features as an argument, so tests can pretend a CPU.
#pragma once

#include <string>
#include <string_view>

#include "core/config/config.h"
#include "core/config/schema.h"

namespace uavmarl::nn {

// kF32: fp32 by our own kernel (gemm.h), the same bits on every x86-64 CPU for a build's
// instruction set. kF32Onednn: fp32 by oneDNN's matmul for training batches (more than 16
// columns), which runs the paper network's products at 1.4x ours on an AMD EPYC
// (bench nn), the same bits at any thread count on one machine, but oneDNN picks its
// kernel and blocking by the CPU, so other CPUs may give other bits. kBf16: mixed precision.
enum class Precision { kF32, kF32Onednn, kBf16 };

// "f32", "f32_onednn", "bf16".
const char* precision_name(Precision precision);

struct CpuFeatures {
  bool avx512f = false;
  bool avx512_bf16 = false;
  bool amx_tile = false;  // cpuid
  bool amx_bf16 = false;  // cpuid
  bool amx_os = false;    // XCR0 has the tile state and Linux granted its use to this process

  bool amx_usable() const { return amx_tile && amx_bf16 && amx_os; }
  // bf16 dot products: AMX tiles or avx512_bf16's vdpbf16ps (oneDNN's avx512_core_bf16).
  bool bf16_usable() const { return amx_usable() || avx512_bf16; }
  // What the products can use, best first: "amx_bf16", "avx512_bf16", "avx512f" or "baseline".
  std::string isa() const;
};

// This CPU, detected once (the AMX permission request is made on the first call).
const CpuFeatures& detected_cpu_features();

// REQUESTED is "auto", "f32", "f32_onednn" or "bf16". auto: bf16 where FEATURES have bf16
// dot products (avx512_bf16 or AMX), f32 elsewhere. bf16 on a CPU without them throws
// UsageError naming what is missing.
Precision resolve_precision(std::string_view requested, const CpuFeatures& features);

// "2.6.3": the oneDNN that runs the bf16 products (the library loaded, not the header).
std::string onednn_version();

// nn.precision.
void declare_nn_keys(config::Schema& schema);
// nn.precision of CONFIG resolved on this CPU; f32 when the schema lacks the key.
Precision precision_from(const config::Config& config);

}  // namespace uavmarl::nn
