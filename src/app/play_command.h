// ./kw play's loop, shared with ./kw demo (which plays the mixed routine with the viewer on).
#pragma once

#include <memory>
#include <string>

#include "character/skeleton.h"
#include "live/play_session.h"
#include "params/param_table.h"

namespace kw::app {

struct PlayArgs {
  // a performance file, "routine:NAME" (the project's scripted routines,
  // performer/performance_script.h) or "ws" (live poses over the WebSocket)
  std::string input;
  std::string format = "auto";
  // the θ source, at most one of them; none: the shipped table (with_default_controller)
  std::string params;     // a parameter table, θ blended at the person's P
  bool baseline = false;  // the baseline θ for every P
  std::string theta;      // a θ file (kw tune), one θ for every P
  bool fast = false;      // as fast as possible instead of paced to the clock
  double seconds = 0.0;   // 0: the input's length (forever for "ws")
  bool loop = false;
  std::string record;
  bool json = false;
  std::string serve;  // HOST:PORT of the viewer and the pose WebSocket; empty: off (but for ws)
  std::string web_root = std::string(KW_DATA_DIR) + "/../web";
  // a folder whose performance files the viewer's recording chooser offers (besides the
  // routines)
  std::string recordings;
  bool print_url = false;     // "viewer: URL" on stdout once serving
  std::string game = "none";  // a demo game: stones, boxes (src/games/game.h)
  unsigned seed = 1;          // the game's seed: its throws and pool sizes
  // what of the person the biped copies: any of trunk, arms, knees, comma-separated, or none
  std::string copy = "trunk,arms,knees";
  // how a BVH input is read (bvh/bvh_import.h): its unit, up axis, a name table; empty: guessed
  std::string bvh_unit, bvh_up, bvh_map;
  // the walk the biped walks (BVH); empty: a table's own base walk, else data/base_walk.bvh
  std::string reference;
};

// `args` with the θ source filled in when none is named: the shipped table
// (default_param_table_path(), docs/optimization.md) when the checkout has it, else the baseline.
PlayArgs with_default_controller(PlayArgs args);

// The θ source the arguments name (a table, a θ file or the baseline) with the controller
// settings it goes with, and what of the person the biped copies. Throws InputError.
struct PlayController {
  ThetaSource theta;
  PlayOptions options;
  std::shared_ptr<const ParamTable> table;  // with --params
};
PlayController make_play_controller(const PlayArgs& args, const Skeleton& skeleton);

// The walk the biped walks under `c`: `reference` if named, else the table's own base walk
// (params/table_base_walk.h) with a table, else the shipped base walk.
std::shared_ptr<const ReferenceMotion> play_walk(const Skeleton& skeleton, const PlayController& c,
                                                 const std::string& reference);
// the file play_walk reads
std::string play_walk_name(const PlayController& c, const std::string& reference);

// Plays and prints the result (one JSON line; a summary line before it unless args.json).
// Throws InputError for bad arguments or input.
void run_play(const PlayArgs& args);

}  // namespace kw::app
