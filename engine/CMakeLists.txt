# engine/: physics, integration, events, trajectory, design space, sweep scheduling, optimization
# math. No I/O. One static library per layer; each links only the layers below it:
#   core <- models <- flight (with integrators, guidance) <- design <- sweep <- optimize;   core <- analysis
function(theo_engine_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${L_DEPENDS})
  # The engine never reads errno after a math call, so sqrt needs no error branch (values are
  # unchanged: bench/README.md issue 10, -1.0 % instructions, /cases bitwise identical).
  target_compile_options(${name} PRIVATE -fno-math-errno)
endfunction()

# core/: units, errors, value ranges, tables, number text.
theo_engine_layer(theo_core DEPENDS Eigen3::Eigen SOURCES
  core/field_violation.cpp core/normal_distribution.cpp core/number_text.cpp core/table1d.cpp core/value_range.cpp)
# models/: planet, atmosphere, aerodynamics, propulsion, vehicle, pitch program, frames, orbits.
theo_engine_layer(theo_models DEPENDS theo_core SOURCES
  models/aerodynamics.cpp models/atmosphere_table.cpp models/atmosphere_us76.cpp models/geodetic.cpp
  models/initial_state.cpp models/local_frame.cpp models/mission.cpp models/orbit_elements.cpp
  models/pitch_program.cpp models/planet.cpp models/propulsion.cpp models/vehicle.cpp models/wind_profile.cpp)
# integrators/: ODE methods, step control, dense output, events (header templates and options).
theo_engine_layer(theo_integrators DEPENDS theo_core SOURCES integrators/integrator_options.cpp)
# guidance/: closed-loop guidance laws and their conic predictions (pure math on states).
theo_engine_layer(theo_guidance DEPENDS theo_core SOURCES
  guidance/conic_propagation.cpp guidance/guidance_config.cpp guidance/upfg.cpp)
# flight/: the equations of motion, one trajectory, its record and history.
theo_engine_layer(theo_flight DEPENDS theo_models theo_integrators theo_guidance SOURCES
  flight/flight.cpp flight/flight_config.cpp flight/flight_dynamics.cpp flight/flight_guidance.cpp flight/flight_history.cpp
  flight/flight_result.cpp flight/flight_result_columns.cpp flight/flight_throttle.cpp flight/shared_rise.cpp
  flight/target_check.cpp)
# design/: the design-parameter registry, design points and spaces, grids.
theo_engine_layer(theo_design DEPENDS theo_flight SOURCES
  design/design_parameters.cpp design/design_space.cpp design/dispersion.cpp design/sample_stream.cpp
  design/sweep_grid.cpp)
# sweep/: task-parallel sweeps (oneTBB), shared rises, the post-filter, case ranking.
theo_engine_layer(theo_sweep DEPENDS theo_design TBB::tbb SOURCES
  sweep/case_ranking.cpp sweep/shared_rises.cpp sweep/sweep_filter.cpp sweep/sweep_runner.cpp)
# optimize/: NLP solvers (NLopt), global searches (pagmo2) and the flight design problem.
theo_engine_layer(theo_optimize DEPENDS theo_sweep NLopt::nlopt Pagmo::pagmo SOURCES
  optimize/auglag_solver.cpp optimize/cmaes_search.cpp optimize/flight_design_problem.cpp
  optimize/global_search.cpp optimize/global_search_options.cpp optimize/limit_relaxation.cpp optimize/nlopt_driver.cpp optimize/nlp_options.cpp
  optimize/nlp_problem.cpp optimize/nlp_solver.cpp
  optimize/pagmo_driver.cpp optimize/sade_search.cpp optimize/seed_ranking.cpp optimize/slsqp_solver.cpp)
# analysis/: velocity budgets, optimal staging, surfaces and intersection curves (thesis Chapter 6).
theo_engine_layer(theo_analysis DEPENDS theo_core SOURCES
  analysis/bracketed_search.cpp analysis/half_stage_budget.cpp analysis/intersection_curves.cpp
  analysis/optimal_staging.cpp analysis/poly_surface.cpp analysis/sample_statistics.cpp analysis/velocity_budget.cpp)
