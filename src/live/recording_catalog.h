// What the viewer's recording chooser offers (docs/protocol.md, "recording"): the project's
// scripted routines by name, then the performance files of a folder by file name. A client only
// ever sends a name from this list, never a path.
#pragma once

#include <map>
#include <string>

namespace kw {

// name → what open_performance_source (file_source.h) takes: "routine:NAME" or the file's path.
// Files whose names are not control names (net/control_command.h) or are "live" are left out.
// `folder` empty: the routines only. Throws InputError if the folder cannot be read.
std::map<std::string, std::string> recording_catalog(const std::string& folder);

}  // namespace kw
