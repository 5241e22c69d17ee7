# wetdem_verification: the harness behind `wetdem verify` and `wetdem reference` (issue 7).
#   csv, reference   tables and stored references with their provenance (NaN rejected)
#   case_spec        cases/<name>/case.toml: what a case shows, its commands, comparisons, figures
#   compare          |value - ref| <= max(rel |ref|, abs), rows matched by key
#   runner, process  the run and compare steps of one case (separate processes for ctest / job arrays)
#   parallel         the run steps of many cases as concurrent child processes (wetdem verify --jobs)
#   figures, report  gnuplot figures; summary.json, report.md, report.html
#   golden, closedform_tables   regenerating references (`wetdem reference ...`)
#   ensemble         seed ensembles: member runs, mean/sd/min/max per key, leave-one-out check of the bands
#   toolchain        the compiler and build type, for the bitwise goldens
#   slurm            independent runs as one Slurm job array: task list, sbatch script, submit, wait (squeue)
add_library(wetdem_verification STATIC
  csv.cpp reference.cpp case_spec.cpp case_expansion.cpp compare.cpp process.cpp root.cpp figures.cpp runner.cpp report.cpp
  report_model.cpp report_paper_tables.cpp report_markdown.cpp report_html.cpp
  golden.cpp closedform_tables.cpp parallel.cpp ensemble.cpp toolchain.cpp slurm.cpp)
target_include_directories(wetdem_verification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wetdem_verification
  PUBLIC wetdem::model nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::TOMLPP wetdem_warnings)
# The repository root the CLI falls back to when neither --root nor $WETDEM_ROOT is given.
target_compile_definitions(wetdem_verification PUBLIC WETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The build type the bitwise goldens record (`# build:`), next to the compiler (toolchain.cpp).
set_source_files_properties(toolchain.cpp PROPERTIES COMPILE_DEFINITIONS WETDEM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
