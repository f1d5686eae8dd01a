# experiments/ holds two code wings beside its data folders (configs, environments, robots,
# plots, slurm): scenes/ reads scene files into problems; app/ is the `ritstar` program.
add_subdirectory(scenes)
add_subdirectory(app)
