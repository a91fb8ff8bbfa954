# app: wires sim and render, in rooms (docs/architecture.md): run/ (headless runs and their files),
# studies/ (the paper's experiments, the speed-against-error study, MPI units), ui/ (the
# interactive application; the only room linking ImGui and GLFW) and cli/ (the command line: one
# file per subcommand, and the `fluidbed` executable). Inside app: cli -> {ui, studies, run},
# ui -> run, studies -> run.
add_subdirectory(run)
add_subdirectory(studies)
add_subdirectory(ui)
add_subdirectory(cli)
