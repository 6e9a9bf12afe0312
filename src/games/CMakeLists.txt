kw_add_library(kw_games DEPS kw_live)
