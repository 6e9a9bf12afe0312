kw_add_library(kw_live DEPS kw_performer kw_params kw_rollout kw_input kw_net)
# the soak's performances: the project's base walk and the shared folder's Kinect v2 recordings
target_compile_definitions(kw_live PRIVATE KW_DATA_DIR="${KW_DATA_DIR}")
