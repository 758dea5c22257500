// The grammar compiler on arbitrary bytes: must return diagnostics, never crash or hang. A
// grammar that compiles must generate GLSL and resolve points on a few frames without
// hitting the step bound (the compiler promises that bound for every valid grammar).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "grammar/evaluator.hpp"
#include "grammar/glsl_codegen.hpp"
#include "grammar/library.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace polis::grammar;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const LibraryResult r = compileSources({{"fuzz.fgr", text}});
  if (r.ok == hasErrors(r.diagnostics)) std::abort();
  for (const auto& d : r.diagnostics)
    if (d.message.rfind("internal error", 0) == 0) std::abort();  // an exception escaped a pass
  if (!r.ok) return 0;
  if (generateGlsl(r.library).find("evalFacade(uint grammar") == std::string::npos) std::abort();
  const float sizes[][2] = {{0.0f, 0.0f}, {1.5f, 2.0f}, {12.0f, 9.5f}, {70.0f, 30.0f}};
  for (uint32_t g = 0; g < r.library.grammars.size(); ++g)
    for (const auto& s : sizes) {
      FacadeAttributes f;
      f.width_m = s[0];
      f.height_m = s[1];
      f.levels = std::max(1.0f, std::floor(s[1] / 3.0f));
      f.seed = 99;
      f.entrance_count = 2;
      f.entrance_u = {s[0] * 0.2f, s[0] * 0.25f, 0, 0};
      f.entrance_main_mask = 2;
      for (int i = 0; i <= 6; ++i)
        for (int j = 0; j <= 6; ++j) {
          const EvalResult e = evaluate(r.library, g, f, s[0] * static_cast<float>(i) / 6.0f, s[1] * static_cast<float>(j) / 6.0f);
          if (e.step_bound_hit || e.terminal >= r.library.terminals.size()) std::abort();
        }
    }
  return 0;
}
