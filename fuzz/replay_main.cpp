// The fuzz targets without libFuzzer: a main that feeds each file named on the command line to
// LLVMFuzzerTestOneInput once. The regular build (any compiler) builds every target this way and
// CTest replays the seed corpus and the regression inputs through it, so a target that no longer
// compiles against the readers' API, or an old finding that comes back, fails the ordinary test
// suite and not only CI's fuzzing job.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::cerr << "replay: cannot read " << argv[i] << "\n";
      return 2;
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << "replay: " << (argc - 1) << " inputs\n";
  return 0;
}
