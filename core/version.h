// Version of the build, written into every result file.
#pragma once

namespace uavmarl {
const char* version();
const char* git_commit();
}  // namespace uavmarl
