#include "live/file_source.h"

#include <gtest/gtest.h>

#include "character/character.h"
#include "core/error.h"
#include "performer/performance_script.h"

namespace kw {
namespace {

TEST(OpenPerformanceSource, ARoutineByNameOrAFileByPath) {
  const Skeleton sk = make_character();
  const auto routine = open_performance_source(sk, "routine:wave", InputFormat::kAuto, false);
  EXPECT_EQ(routine->name(), "routine:wave");
  EXPECT_NEAR(routine->duration_s(), render_performance(sk, "wave").size() / kPoseRateHz, 1e-9);
  const auto file = open_performance_source(sk, std::string(KW_DATA_DIR) + "/performances/wave.csv",
                                            InputFormat::kAuto, false);
  EXPECT_NE(file->name().find("wave.csv"), std::string::npos) << file->name();
  EXPECT_THROW(open_performance_source(sk, "routine:nope", InputFormat::kAuto, false), InputError);
}

TEST(FileSource, ALoopingSourceNeverEnds) {
  const Skeleton sk = make_character();
  const auto source = open_performance_source(sk, "routine:stand", InputFormat::kAuto, true);
  const long n = std::lround(source->duration_s() * kPoseRateHz);
  for (long k = 0; k < 3 * n; ++k) source->next();
  EXPECT_FALSE(source->ended());
  EXPECT_GE(source->loops(), 2);
}

}  // namespace
}  // namespace kw
