# Reports of a grid optimisation (Lee & Kwon 2017 §7, Table 1): the per-stage summary and the
# picture of the optimised parameter space. Cairo (Debian libcairo2-dev) draws the picture: lines,
# text and PNG output without writing a rasteriser or a font renderer here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
kw_add_library(kw_report DEPS kw_params PkgConfig::CAIRO)
