#include "core/nn/precision.h"

#include <cpuid.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <oneapi/dnnl/dnnl.hpp>

#include "core/error.h"

namespace uavmarl::nn {
namespace {

// Linux's permission request for a dynamically enabled XSAVE feature (asm/prctl.h).
constexpr long kArchReqXcompPerm = 0x1023;
constexpr long kXfeatureXtiledata = 18;

unsigned long long xcr0() {
  unsigned int eax = 0, edx = 0;
  __asm__ volatile("xgetbv" : "=a"(eax), "=d"(edx) : "c"(0));
  return (static_cast<unsigned long long>(edx) << 32) | eax;
}

CpuFeatures detect() {
  CpuFeatures f;
  unsigned int eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return f;
  const bool osxsave = (ecx >> 27) & 1;
  if (!osxsave || __get_cpuid_max(0, nullptr) < 7) return f;
  const unsigned long long xcr = xcr0();
  const bool os_avx512 = (xcr & 0xe6) == 0xe6;                 // SSE, AVX, opmask, ZMM state
  const bool os_tiles = (xcr & (3ull << 17)) == (3ull << 17);  // XTILECFG, XTILEDATA
  __cpuid_count(7, 0, eax, ebx, ecx, edx);
  f.avx512f = os_avx512 && ((ebx >> 16) & 1);
  f.amx_bf16 = (edx >> 22) & 1;
  f.amx_tile = (edx >> 24) & 1;
  const unsigned int max_subleaf = eax;
  if (max_subleaf >= 1) {
    __cpuid_count(7, 1, eax, ebx, ecx, edx);
    f.avx512_bf16 = f.avx512f && ((eax >> 5) & 1);
  }
  // Linux (5.16+) hands out the 8 KiB tile state only on request; oneDNN asks too, but
  // asking here tells whether it will be granted.
  f.amx_os =
      f.amx_tile && os_tiles && syscall(SYS_arch_prctl, kArchReqXcompPerm, kXfeatureXtiledata) == 0;
  return f;
}

}  // namespace

const char* precision_name(Precision precision) {
  switch (precision) {
    case Precision::kBf16:
      return "bf16";
    case Precision::kF32Onednn:
      return "f32_onednn";
    case Precision::kF32:
      break;
  }
  return "f32";
}

std::string CpuFeatures::isa() const {
  if (amx_usable()) return "amx_bf16";
  if (avx512_bf16) return "avx512_bf16";
  if (avx512f) return "avx512f";
  return "baseline";
}

const CpuFeatures& detected_cpu_features() {
  static const CpuFeatures features = detect();
  return features;
}

Precision resolve_precision(std::string_view requested, const CpuFeatures& features) {
  if (requested == "f32") return Precision::kF32;
  if (requested == "f32_onednn") return Precision::kF32Onednn;
  if (requested == "auto") return features.bf16_usable() ? Precision::kBf16 : Precision::kF32;
  if (requested != "bf16") {
    throw UsageError("nn.precision = " + std::string(requested) +
                     "; allowed: auto, f32, f32_onednn, bf16");
  }
  if (features.bf16_usable()) return Precision::kBf16;
  std::string why = "this CPU has neither avx512_bf16 nor a usable AMX unit";
  if (features.amx_tile && features.amx_bf16) {
    why =
        "this CPU has AMX but the operating system did not grant its tile data, and it "
        "lacks avx512_bf16";
  }
  throw UsageError(
      "nn.precision = bf16 needs bf16 dot products (avx512_bf16, as on AMD Zen 4 "
      "or Intel Cooper Lake, or Intel AMX); " +
      why + " (it has " + features.isa() + "); use nn.precision = auto or f32");
}

std::string onednn_version() {
  const dnnl_version_t* v = dnnl_version();
  return std::to_string(v->major) + "." + std::to_string(v->minor) + "." + std::to_string(v->patch);
}

void declare_nn_keys(config::Schema& schema) {
  schema.add(config::choice_key(
      "nn.precision", "f32", {"auto", "f32", "f32_onednn", "bf16"},
      "Matrix products of every built-in algorithm's dense and LSTM layers, batches of more "
      "than 16 columns (acting for one fleet stays on our fp32 kernel): bf16 inputs with fp32 "
      "accumulation and fp32 weights; fp32 by our kernel (f32: the same bits on every CPU) or "
      "by oneDNN's (f32_onednn: faster, the same bits at any thread count, but not across "
      "CPUs); auto: bf16 where the CPU has bf16 dot products (avx512_bf16 or AMX), f32 "
      "elsewhere. f32 by default, so that a configuration gives the same bits on every "
      "machine"));
}

Precision precision_from(const config::Config& config) {
  if (!config.schema().contains("nn.precision")) return Precision::kF32;
  return resolve_precision(config.get_string("nn.precision"), detected_cpu_features());
}

}  // namespace uavmarl::nn
