// Replays files (or every file of folders) through a fuzz target's
// LLVMFuzzerTestOneInput, for builds without libFuzzer: its corpus and the
// crashes it once found run as a ctest test (Testing/Fuzzing/CMakeLists.txt).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i)
  {
    if (fs::is_directory(argv[i]))
    {
      for (const auto& entry : fs::recursive_directory_iterator(argv[i]))
        if (entry.is_regular_file())
          files.push_back(entry.path());
    }
    else if (fs::is_regular_file(argv[i]))
      files.emplace_back(argv[i]);
    else
    {
      std::fprintf(stderr, "%s: no such file or folder\n", argv[i]);
      return 1;
    }
  }
  if (files.empty())
  {
    std::fprintf(stderr, "no input to replay\n");
    return 1;
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files)
  {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%zu inputs replayed without a crash or a broken promise\n", files.size());
  return 0;
}
