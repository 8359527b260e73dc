#pragma once
// Shared by the fuzz targets: the input as a temporary file for readers that take a path, and
// the rule for what counts as a clean rejection.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ompl_deform::fuzz {

/** \brief Paths of the temporary input files written so far (never destroyed: the exit
    handler that removes the files runs after static destructors). */
inline std::vector<std::string>& tempFiles() {
  static auto* files = new std::vector<std::string>;
  return *files;
}

/** \brief Folder of this process's temporary input files, under $TMPDIR, else /dev/shm (memory,
    no disk writes), else /tmp; created once, it and the files are removed at exit. */
inline const std::string& tempDir() {
  static const std::string* dir = [] {
    const char* base = std::getenv("TMPDIR");
    if (!base || !*base) base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    std::string templ = std::string(base) + "/ompl_deform_fuzz_XXXXXX";
    if (!mkdtemp(templ.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    std::atexit([] {
      for (const auto& p : tempFiles()) std::remove(p.c_str());
      rmdir(tempDir().c_str());
    });
    return new std::string(templ);
  }();
  return *dir;
}

/** \brief Write \p data to "<tempDir>/<name>" and return the path. */
inline std::string writeInput(std::string_view data, const std::string& name) {
  const std::string path = tempDir() + "/" + name;
  if (std::find(tempFiles().begin(), tempFiles().end(), path) == tempFiles().end())
    tempFiles().push_back(path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  out.close();
  if (!out) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

/** \brief The two files of an input that holds them joined by \p separator (e.g. "\n@ele\n"):
    the text before its first occurrence and the text after it (no separator: all of the input,
    and an empty second file). */
inline std::pair<std::string_view, std::string_view> splitInput(std::string_view all,
                                                                std::string_view separator) {
  const std::size_t cut = all.find(separator);
  if (cut == std::string_view::npos) return {all, std::string_view()};
  return {all.substr(0, cut), all.substr(cut + separator.size())};
}

/** \brief Run \p read on one input: a reader may reject the input only with a
    std::runtime_error (the project's FemError, GpError, PlanningError and the parsers' errors
    derive from it). Anything else (std::length_error, std::out_of_range, std::bad_alloc, ...)
    is a bug and aborts, so that libFuzzer reports it. */
template <class Read>
void expectCleanResult(Read&& read) {
  try {
    read();
  } catch (const std::runtime_error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reader threw a non-runtime_error exception: %s\n", e.what());
    std::abort();
  }
}

}  // namespace ompl_deform::fuzz
