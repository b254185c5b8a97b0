#include "compiler/object_cache.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "llvm/ADT/StringExtras.h"
#include "llvm/Support/BLAKE3.h"
#include "llvm/Support/MemoryBuffer.h"
#include "compiler_fingerprint.h"

namespace vsl {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kHeader = "VSL compiled object, format 1\n";
constexpr std::string_view kSuffix = ".o";

std::string Digest(std::string_view bytes) {
  llvm::BLAKE3 hasher;
  hasher.update(llvm::StringRef(bytes.data(), bytes.size()));
  return llvm::toHex(hasher.final(), /*LowerCase=*/true);
}

}  // namespace

ObjectCodeCache::ObjectCodeCache(std::string folder, Notice notice, std::string salt, std::uintmax_t cap_bytes)
    : folder_(std::move(folder)), notice_(std::move(notice)), salt_(std::move(salt)), cap_bytes_(cap_bytes) {}

std::string ObjectCodeCache::CompilerFingerprint() { return VSL_COMPILER_FINGERPRINT; }

std::string ObjectCodeCache::DefaultFolder() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "vsl").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "vsl").string();
  return "";
}

std::string ObjectCodeCache::Key(std::initializer_list<std::string_view> parts) {
  llvm::BLAKE3 hasher;
  for (std::string_view part : parts) {
    const std::string length = std::to_string(part.size()) + ":";
    hasher.update(llvm::StringRef(length));
    hasher.update(llvm::StringRef(part.data(), part.size()));
  }
  return llvm::toHex(hasher.final(), /*LowerCase=*/true);
}

void ObjectCodeCache::Tell(const std::string& notice) const {
  std::lock_guard<std::mutex> lock(notice_mutex_);
  if (notice_) notice_(notice);
}

std::string ObjectCodeCache::Path(const std::string& key) const {
  return (fs::path(folder_) / (key + std::string(kSuffix))).string();
}

std::optional<std::string> ObjectCodeCache::Load(const std::string& key) const {
  const std::string path = Path(key);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  auto file = llvm::MemoryBuffer::getFile(path, /*IsText=*/false, /*RequiresNullTerminator=*/false);
  if (!file) {
    Tell("cannot read the compiled-code cache entry " + path + " (" + file.getError().message() +
            "); compiling instead");
    return std::nullopt;
  }
  std::string_view bytes((*file)->getBufferStart(), (*file)->getBufferSize());
  // Header, 64 hex digits of the object's digest and a newline, then the object.
  const size_t digest_end = kHeader.size() + 64;
  bool intact = bytes.size() > digest_end + 1 && bytes.substr(0, kHeader.size()) == kHeader &&
                bytes[digest_end] == '\n';
  std::string_view object = intact ? bytes.substr(digest_end + 1) : std::string_view();
  intact = intact && Digest(object) == bytes.substr(kHeader.size(), 64);
  if (!intact) {
    Tell("the compiled-code cache entry " + path + " is damaged (truncated or altered); it is removed "
            "and the vessel compiled again");
    fs::remove(path, ec);
    return std::nullopt;
  }
  fs::last_write_time(path, fs::file_time_type::clock::now(), ec);  // recently used
  return std::string(object);
}

void ObjectCodeCache::Store(const std::string& key, std::string_view object) const {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) {
    Tell("cannot create the compiled-code cache folder " + folder_ + " (" + ec.message() +
            "); the next run compiles again");
    return;
  }
  // A name no other process or thread uses, in the same folder so that the rename is atomic.
  static std::atomic<int> counter{0};
  const std::string temporary = (fs::path(folder_) / ("." + key + "." + std::to_string(::getpid()) + "." +
                                                      std::to_string(counter++) + ".tmp"))
                                    .string();
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << kHeader << Digest(object) << '\n';
    out.write(object.data(), static_cast<std::streamsize>(object.size()));
    out.close();
    if (!out) {
      fs::remove(temporary, ec);
      Tell("cannot write to the compiled-code cache folder " + folder_ + "; the next run compiles again");
      return;
    }
  }
  fs::rename(temporary, Path(key), ec);
  if (ec) {
    fs::remove(temporary, ec);
    Tell("cannot store a compiled-code cache entry in " + folder_ + "; the next run compiles again");
    return;
  }
  KeepUnderCap();
}

void ObjectCodeCache::KeepUnderCap() const {
  struct Entry {
    fs::path path;
    fs::file_time_type used;
    std::uintmax_t size;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder_, ec)) {
    const std::string name = e.path().filename().string();
    if (!name.ends_with(kSuffix) || name.starts_with(".")) continue;
    std::error_code size_ec, time_ec;
    Entry entry{e.path(), e.last_write_time(time_ec), e.file_size(size_ec)};
    if (size_ec || time_ec) continue;
    total += entry.size;
    entries.push_back(std::move(entry));
  }
  if (total <= cap_bytes_) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const Entry& e : entries) {
    if (total <= cap_bytes_) break;
    if (fs::remove(e.path, ec)) total -= e.size;
  }
}

bool ObjectCodeCache::Clear(const std::string& folder, int* removed, std::string* error) {
  *removed = 0;
  std::error_code ec;
  if (!fs::exists(folder, ec)) return true;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours = (name.size() == 64 + kSuffix.size() && name.ends_with(kSuffix)) ||
                      (name.starts_with(".") && name.ends_with(".tmp"));
    if (!ours || !entry.is_regular_file()) continue;
    if (fs::remove(entry.path(), ec)) ++*removed;
    if (ec) {
      *error = "cannot remove " + entry.path().string() + ": " + ec.message();
      return false;
    }
  }
  if (ec) {
    *error = "cannot read the folder " + folder + ": " + ec.message();
    return false;
  }
  return true;
}

}  // namespace vsl
