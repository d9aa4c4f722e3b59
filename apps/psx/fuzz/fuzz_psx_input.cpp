// Fuzz target over the input path of psx: the bytes of a file, read as PLY, OFF or
// XYZ (chosen by the first byte modulo 3: '0' PLY, '1' OFF, '2' XYZ), then, for small accepted
// sets, the PCA normals every command starts from. A refusal (psx_cli::Failure, exit code 3) or
// a parameter error is a correct answer; anything else escapes and is reported as a crash.
//
// Built two ways (apps/psx/CMakeLists.txt): with clang's libFuzzer and sanitizers as psx_fuzz
// (option PSX_FUZZ, scripts/fuzz), and with any compiler as psx_fuzz_replay, which runs the
// files given on its command line, the committed corpus of this folder among them, in CTest.
#include "../psx_input.h"

#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>

#include <cstddef>
#include <cstdint>
#include <iostream>
#include <stdexcept>
#include <string>

namespace {

void read_and_use(const std::string& bytes, psx_cli::Format format)
{
  psx_cli::Point_set points = psx_cli::read_points_from_bytes(bytes, format, "fuzz input");
  if(points.size() < 2 || points.size() > 256)
    return; // the normals of large sets only cost time here
  points.add_normal_map();
  const unsigned k = unsigned(std::min<std::size_t>(8, points.size()));
  CGAL::Point_set_processing_ext::estimate_pca_normals<CGAL::Sequential_tag>(
    points, k, CGAL::Point_set_processing_ext::parameters::normal_map(points.normal_map()));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // CGAL's readers explain each refusal on std::cerr: silenced, since libFuzzer and the
  // sanitizers report on file descriptor 2 directly.
  static const bool silenced = (std::cerr.rdbuf(nullptr), true);
  (void)silenced;
  if(size == 0)
    return 0;
  const auto format = psx_cli::Format(data[0] % 3);
  try {
    read_and_use(std::string(reinterpret_cast<const char*>(data) + 1, size - 1), format);
  } catch(const psx_cli::Failure&) {
  } catch(const std::invalid_argument&) {
  }
  return 0;
}

#ifdef PSX_FUZZ_REPLAY
#include <fstream>
#include <iostream>
#include <iterator>

// Runs the target once per file named on the command line.
int main(int argc, char** argv)
{
  for(int i = 1; i < argc; ++i) {
    std::ifstream file(argv[i], std::ios::binary);
    if(!file) {
      std::cerr << "psx_fuzz_replay: cannot read " << argv[i] << "\n";
      return 1;
    }
    const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << "psx_fuzz_replay: " << argc - 1 << " inputs, no crash\n";
  return 0;
}
#endif
