// Replay driver for the fuzz targets when they are not built with libFuzzer: runs every file of
// the seed corpus, then a fixed number of deterministic mutations of them (byte flips, inserts,
// truncations, splices). It makes each target a fast CTest that still explores bad input;
// configure with -DPOLIS_FUZZ=ON and clang for real coverage-guided fuzzing.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR [MUTATIONS]\n", argv[0]);
    return 2;
  }
  const int mutations = argc > 2 ? std::atoi(argv[2]) : 300;
  std::vector<std::string> corpus;
  for (const auto& entry : std::filesystem::directory_iterator(argv[1])) {
    std::ifstream in(entry.path(), std::ios::binary);
    corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (corpus.empty()) {
    std::fprintf(stderr, "empty corpus %s\n", argv[1]);
    return 2;
  }
  for (const auto& input : corpus)
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());

  std::mt19937 rng(12345);
  for (int i = 0; i < mutations; ++i) {
    std::string input = corpus[rng() % corpus.size()];
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits && !input.empty(); ++e) {
      const size_t at = rng() % input.size();
      switch (rng() % 5) {
        case 0: input[at] = static_cast<char>(rng()); break;
        case 1: input.insert(at, 1, "<>\"'=,.;:-#0123456789\n\x00\xff"[rng() % 24]); break;
        case 2: input.erase(at, 1 + rng() % 16); break;
        case 3: input.resize(at); break;
        default: {
          const std::string& other = corpus[rng() % corpus.size()];
          const size_t from = rng() % other.size();
          input.insert(at, other.substr(from, 1 + rng() % 64));
        }
      }
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());
  }
  std::printf("%zu corpus inputs and %d mutations ran without a crash\n", corpus.size(), mutations);
  return 0;
}
