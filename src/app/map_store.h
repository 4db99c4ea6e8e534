// Map files on disk: a crash-safe save (temporary file, fsync, backup, rename, folder fsync) and a
// load that validates the file and falls back to the backup. The encoding is core/map_file.h.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "bodynav/common/result.h"
#include "core/map_file.h"

namespace bodynav::app {

// The steps of a save, in order (for the fault-injection hook of the tests).
enum class SaveStep : uint8_t { Create, Write, Sync, Backup, Rename, SyncFolder };
const char* saveStepName(SaveStep s);

// Called before each step; returning false makes that step fail as an I/O error would (EIO).
using SaveHook = std::function<bool(SaveStep)>;

inline std::string mapBackupPath(const std::string& path) {
  return path + ".bak";
}
inline std::string mapTempPath(const std::string& path) {
  return path + ".tmp";
}

// Writes PATH.tmp and fsyncs it, makes the current PATH the backup PATH.bak, renames PATH.tmp
// over PATH and fsyncs the folder. A crash at any point leaves PATH or PATH.bak loadable: PATH is
// replaced only by an atomic rename of a complete, synced file, and the backup is a hard link to
// the old PATH (where the file system has no hard links, the old PATH is renamed to PATH.bak
// first and the loader falls back to it). On an error PATH is as it was and PATH.tmp is removed;
// the message names the file and the cause (e.g. "No space left on device").
// `keep_backup`: leave PATH.bak as it is and let the new map replace PATH (for when PATH is
// known to be corrupt, so that it must not become the backup).
Status saveMapBytes(const std::string& path, std::span<const uint8_t> bytes,
                    const SaveHook& hook = {}, bool keep_backup = false);

// The bytes of a map file, refused unread when larger than a map within the limits can be.
Result<std::vector<uint8_t>> readMapBytes(const std::string& path, const core::MapLimits& limits);

// Reads and validates one file (no fallback). The size is checked against the limits before
// anything is read.
Result<core::MapData> loadMapFile(const std::string& path, const core::MapLimits& limits);

struct LoadedMap {
  core::MapData map;
  std::string from;                // the file it came from (PATH or PATH.bak)
  std::vector<std::string> notes;  // what went wrong with PATH when the backup was used
};

// PATH, or PATH.bak when PATH is missing or refused (saying why in `notes`). An error when
// neither loads; it names both files and what is wrong with each.
Result<LoadedMap> loadMapWithBackup(const std::string& path, const core::MapLimits& limits);

// Whether PATH or its backup exists (a unit that never saved a map has neither).
bool mapExists(const std::string& path);

}  // namespace bodynav::app
