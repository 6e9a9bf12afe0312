# The standard robustness suite (issue 16): offline measurement of one walk and its controller
# under offsets, pushes, other contacts and a moving or still upper body. It runs cases on the
# optimiser's threads and the live loop, so it sits above both.
kw_add_library(kw_robustness DEPS kw_live kw_optimize kw_params kw_rollout)
# the standard cases' files: the project's performance and the shared folder's CMU walk
target_compile_definitions(kw_robustness PRIVATE KW_DATA_DIR="${KW_DATA_DIR}"
                           KW_SHARED_DATA_DIR="${KW_SHARED_DATA_DIR}")
