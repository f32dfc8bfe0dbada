// The arithmetic of the networks' matrix products (nn.precision): fp32 throughout, or
// mixed precision as torch.autocast on CPU: bf16 inputs, fp32 accumulation and output,
// while the parameters, their gradients and Adam's state stay fp32 (the master copy).
//
// bf16 runs through oneDNN (gemm.h) on the CPU's bf16 dot products: Intel AMX tiles
// (amx_tile + amx_bf16, enabled by the OS) or avx512_bf16's vdpbf16ps (AMD Zen 4, Intel
// Cooper Lake; oneDNN's avx512_core_bf16 kernels), both well ahead of fp32 on the paper's
// network. A CPU without either has no bf16 arithmetic: oneDNN then converts bf16 to fp32
// and runs slower than our fp32, so `bf16` is refused there, naming what is missing, and
// `auto` takes bf16 exactly where the dot products exist. The measurements behind these
// rules: experiments/speed/precision.md.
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
// columns), faster than ours (bench nn measures both), the same bits at any thread count on
// one machine, but oneDNN picks its kernel and blocking by the CPU, so other CPUs may give
// other bits. kBf16: mixed precision.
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
