#include "map_store.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace bodynav::app {

const char* saveStepName(SaveStep s) {
  switch (s) {
    case SaveStep::Create:
      return "create";
    case SaveStep::Write:
      return "write";
    case SaveStep::Sync:
      return "sync";
    case SaveStep::Backup:
      return "backup";
    case SaveStep::Rename:
      return "rename";
    case SaveStep::SyncFolder:
      return "sync-folder";
  }
  return "?";
}

namespace {

// Runs the hook: false means "fail this step", reported as EIO.
bool injected(const SaveHook& hook, SaveStep s) {
  if (hook && !hook(s)) {
    errno = EIO;
    return true;
  }
  return false;
}

std::string why() {
  return std::strerror(errno);
}

Status syncFolder(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return makeError(dir + ": cannot open the folder to sync it: " + why());
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  // Some file systems cannot sync a folder (EINVAL); the data files themselves are synced.
  if (rc != 0 && saved != EINVAL) {
    errno = saved;
    return makeError(dir + ": folder sync failed: " + why());
  }
  return {};
}

Status writeAll(int fd, std::span<const uint8_t> bytes, const std::string& name,
                const SaveHook& hook) {
  size_t done = 0;
  bool hooked = false;
  while (done < bytes.size()) {
    // The hook runs halfway, so a failure there leaves a partial temporary file behind it.
    if (!hooked && done >= bytes.size() / 2) {
      hooked = true;
      if (injected(hook, SaveStep::Write)) return makeError(name + ": write failed: " + why());
    }
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return makeError(name + ": write failed: " + why());
    }
    done += static_cast<size_t>(n);
  }
  if (!hooked && injected(hook, SaveStep::Write))
    return makeError(name + ": write failed: " + why());
  return {};
}

}  // namespace

Status saveMapBytes(const std::string& path, std::span<const uint8_t> bytes, const SaveHook& hook,
                    bool keep_backup) {
  const std::string tmp = mapTempPath(path), bak = mapBackupPath(path);
  fs::path parent = fs::path(path).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();

  // 1. The complete new map in PATH.tmp, synced. PATH is not touched yet.
  if (injected(hook, SaveStep::Create)) return makeError(tmp + ": cannot create: " + why());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return makeError(tmp + ": cannot create: " + why());
  auto abandon = [&](Status s) {
    ::close(fd);
    ::unlink(tmp.c_str());
    return s;
  };
  if (auto s = writeAll(fd, bytes, tmp, hook); !s) return abandon(s);
  if (injected(hook, SaveStep::Sync) || ::fsync(fd) != 0)
    return abandon(makeError(tmp + ": sync failed: " + why()));
  if (::close(fd) != 0) {
    const std::string e = why();
    ::unlink(tmp.c_str());
    return makeError(tmp + ": close failed: " + e);
  }

  // 2. The current PATH becomes the backup. A hard link keeps PATH in place throughout; without
  // hard links the old map moves to PATH.bak and is moved back if the rename below fails.
  struct stat st {};
  const bool had_map = !keep_backup && ::stat(path.c_str(), &st) == 0;
  bool moved_old = false;
  if (had_map) {
    if (injected(hook, SaveStep::Backup) || (::unlink(bak.c_str()) != 0 && errno != ENOENT)) {
      const std::string e = why();
      ::unlink(tmp.c_str());
      return makeError(bak + ": cannot replace the backup: " + e);
    }
    if (::link(path.c_str(), bak.c_str()) != 0) {
      if (errno != EPERM && errno != ENOTSUP && errno != EOPNOTSUPP && errno != EXDEV &&
          errno != EMLINK) {
        const std::string e = why();
        ::unlink(tmp.c_str());
        return makeError(bak + ": cannot make the backup: " + e);
      }
      if (::rename(path.c_str(), bak.c_str()) != 0) {
        const std::string e = why();
        ::unlink(tmp.c_str());
        return makeError(bak + ": cannot make the backup: " + e);
      }
      moved_old = true;
    }
    if (auto s = syncFolder(dir); !s) {
      if (moved_old) (void)::rename(bak.c_str(), path.c_str());
      ::unlink(tmp.c_str());
      return s;
    }
  }

  // 3. The atomic switch: PATH is the old map or the new one, never a partial file.
  if (injected(hook, SaveStep::Rename) || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string e = why();
    if (moved_old) (void)::rename(bak.c_str(), path.c_str());
    ::unlink(tmp.c_str());
    return makeError(path + ": cannot rename " + tmp + " over it: " + e);
  }
  // 4. Make the rename durable.
  if (injected(hook, SaveStep::SyncFolder))
    return makeError(dir + ": folder sync failed: " + why() + " (" + path + " is written)");
  return syncFolder(dir);
}

Result<std::vector<uint8_t>> readMapBytes(const std::string& path, const core::MapLimits& limits) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) return makeError(path + ": cannot read the map: " + ec.message());
  // Each known section at its largest (unknown optional ones are allowed as large again).
  const uint64_t max = core::kMapHeaderBytes +
                       2 * core::mapKnownTags().size() *
                           (core::kSectionHeaderBytes + 4 + core::mapMaxSectionBytes(limits));
  if (size > max)
    return makeError(path + ": " + std::to_string(size) + " bytes, more than a map within the " +
                     "tuning's capacities can have (" + std::to_string(max) + ")");
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  std::ifstream f(path, std::ios::binary);
  if (!f) return makeError(path + ": cannot open the map");
  f.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<size_t>(f.gcount()) != bytes.size())
    return makeError(path + ": read failed after " + std::to_string(f.gcount()) + " bytes");
  return bytes;
}

Result<core::MapData> loadMapFile(const std::string& path, const core::MapLimits& limits) {
  auto bytes = readMapBytes(path, limits);
  if (!bytes) return bytes.error();
  return core::decodeMapBytes(bytes.value(), path, limits);
}

bool mapExists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec) || fs::exists(mapBackupPath(path), ec);
}

Result<LoadedMap> loadMapWithBackup(const std::string& path, const core::MapLimits& limits) {
  std::error_code ec;
  const bool has_main = fs::exists(path, ec);
  std::string main_error;
  if (has_main) {
    auto m = loadMapFile(path, limits);
    if (m) return LoadedMap{std::move(m).value(), path, {}};
    main_error = m.message();
  } else {
    main_error = path + ": missing";
  }
  const std::string bak = mapBackupPath(path);
  if (!fs::exists(bak, ec)) return makeError(main_error + "; no backup " + bak);
  auto b = loadMapFile(bak, limits);
  if (!b) return makeError(main_error + "; the backup is refused too: " + b.message());
  return LoadedMap{std::move(b).value(), bak, {main_error, "using the backup " + bak}};
}

}  // namespace bodynav::app
