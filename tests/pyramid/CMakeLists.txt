# tests/pyramid/: distillation loss terms against finite differences and closed forms, the level
# and pyramid checkpoints, and a small closed-loop distillation (learning, determinism).
mpyr_add_test(pyramid_losses_test SOURCES distill_losses_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_model_test SOURCES pyramid_model_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_distill_config_test SOURCES distill_config_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_distillation_test SOURCES level1_distillation_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_runtime_test SOURCES pyramid_runtime_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_level_distillation_test SOURCES level_distillation_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_vae_trainer_test SOURCES vae_trainer_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_latent_interface_test SOURCES latent_interface_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_mixture_interface_test SOURCES mixture_interface_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_latent_traversal_test SOURCES latent_traversal_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_latent_interpolation_test SOURCES latent_interpolation_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_latent_composition_test SOURCES latent_composition_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_latent_edit_test SOURCES latent_edit_test.cpp LIBS mpyr_pyramid)
mpyr_add_test(pyramid_latent_transition_test SOURCES latent_transition_test.cpp LIBS mpyr_pyramid)

# A seeded three-level pyramid with every activation, for the export-format check
# (tests/apps/export_formats_check.py).
add_executable(pyramid_export_sample_writer export_sample_writer.cpp)
target_link_libraries(pyramid_export_sample_writer PRIVATE mpyr_options mpyr_pyramid)
