// ObjectCodeCache: a folder of compiled object code, so that a vessel compiled once is loaded,
// not compiled, by the next process that needs the same code.
//
// An entry is keyed by a hash (BLAKE3) of everything that determines the object code: the
// expression graph the vessel's functions are emitted from (ModuleKeyText of codegen.h: the
// sources after import, folded into the graph; runtime functions by index, as the code names
// them by symbol, not by address), the
// code generation level, the target triple, CPU and features, LLVM's version and the
// compiler's own fingerprint (a hash of its sources, made at build time). A changed literal,
// an edited import, another machine or another build of VSL is another key.
//
// Entries are files "<key>.o" holding a header line, the BLAKE3 digest of the object and the
// object itself: a truncated or corrupted entry fails its digest, is removed with a notice and
// compiled again. An entry is written to a temporary file in the folder and renamed into
// place, so two processes filling the same entry both succeed and a reader never sees half a
// file. Every failure to read or write the folder is a notice (the run only loses time),
// never an error. The folder is kept under a size cap: after a store, the entries least
// recently used (by modification time, which a hit renews) are removed until it fits.
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace vsl {

class ObjectCodeCache {
 public:
  using Notice = std::function<void(const std::string&)>;
  // notice may be null (notices dropped). salt: the compiler's fingerprint, part of every key (a test gives another one to act as
  // another build of VSL). cap_bytes: the folder's size cap.
  ObjectCodeCache(std::string folder, Notice notice, std::string salt = CompilerFingerprint(),
                  std::uintmax_t cap_bytes = std::uintmax_t{256} << 20);

  // The hash of this build's compiler sources and grammar (compiler/fingerprint.cmake).
  static std::string CompilerFingerprint();

  // $XDG_CACHE_HOME/vsl, else $HOME/.cache/vsl (the XDG base directory rule); empty when
  // neither variable is set.
  static std::string DefaultFolder();
  // The hex digest of the parts, each length-prefixed so that no two lists collide by joining.
  static std::string Key(std::initializer_list<std::string_view> parts);

  // The object stored under key; null when there is none, or when it is damaged (then it is
  // removed and the notice says so).
  std::optional<std::string> Load(const std::string& key) const;
  void Store(const std::string& key, std::string_view object) const;

  // Removes every entry of the folder (and stray temporary files); the number removed.
  static bool Clear(const std::string& folder, int* removed, std::string* error);

  const std::string& folder() const { return folder_; }
  const std::string& salt() const { return salt_; }

 private:
  std::string Path(const std::string& key) const;
  void KeepUnderCap() const;
  void Tell(const std::string& notice) const;
  std::string folder_;
  Notice notice_;
  mutable std::mutex notice_mutex_;  // the groups of a build store and tell from their own threads
  std::string salt_;
  std::uintmax_t cap_bytes_;
};

}  // namespace vsl
