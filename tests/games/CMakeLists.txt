kw_add_test(games_test DEPS kw_games kw_performer)
