#include "live/recording_catalog.h"

#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "live/file_source.h"
#include "net/control_command.h"
#include "performer/performance_script.h"

namespace kw {

std::map<std::string, std::string> recording_catalog(const std::string& folder) {
  std::map<std::string, std::string> out;
  for (const std::string& r : performance_names()) out[r] = kRoutinePrefix + r;
  if (folder.empty()) return out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && is_control_name(name) && name != "live")
      out[name] = e.path().string();
  }
  if (ec) throw InputError(folder, 0, "--recordings: " + ec.message());
  return out;
}

}  // namespace kw
