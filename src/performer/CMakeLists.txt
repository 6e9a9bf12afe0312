kw_add_library(kw_performer DEPS kw_sim kw_input kw_reference kw_kinematics kw_character kw_core)
