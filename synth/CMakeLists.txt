# synth/: the synthesis side. Layers, bottom to top (no arrow runs back up):
#   parallel/    ParallelFor with a process-wide thread budget (header-only, depends on nothing)
#   base/        FTC_CHECK (check.h): header-only, standard library only, usable by every layer
#   lti/  state space, interconnection, frequency response, exact norms, Lyapunov,
#         pole placement, step response, margins
#   io/          user-input errors with file and line, YAML/JSON reading, JSON writer
#   plot/        the plot writer (PLplot PNG/SVG; plain data in, no Eigen): for report/ and sim/
#   goals/       tuning goals: weights, goal plants, weighted-gain and pole goals
#   control/     controller structure: polynomial gain surfaces, gain schedules
#   airframe/    rotor geometry -> B_CA, pseudo-inverse, LAE->LVE, physical checks, MRAC model
#   multicopter/ the paper's normalised loop models
#   config/      loaders of requirements, design configurations and gains files
#   tuner/       the structured multi-model tuner (general: knows no multicopter)
#   design/      the multi-model design problem and its evaluation (Tables 2 and 3)
#   report/      text and JSON reports, the design plots (on the plot writer, plot/)
#   cli/         the ftcsynth command: argument parsing only, calls the libraries
add_subdirectory(parallel)
add_subdirectory(lti)
add_subdirectory(io)
add_subdirectory(plot)
add_subdirectory(goals)
add_subdirectory(control)
add_subdirectory(airframe)
add_subdirectory(multicopter)
add_subdirectory(config)
add_subdirectory(tuner)
add_subdirectory(benchmark)
add_subdirectory(design)
add_subdirectory(report)
add_subdirectory(cli)
