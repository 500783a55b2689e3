# tests/rl/: rollout storage, SMDP GAE, PPO loss gradients, config parsing, and PPO learning a
# pendulum balance task on the engine.
mpyr_add_test(rl_rollout_test SOURCES rollout_storage_test.cpp gae_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_ppo_loss_test SOURCES ppo_loss_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_ppo_learning_test SOURCES ppo_learning_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_ppo_config_test SOURCES ppo_config_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_humanoid_env_test SOURCES humanoid_env_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_tracking_task_test SOURCES tracking_task_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_imitation_test SOURCES imitation_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_training_determinism_test SOURCES training_determinism_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_downstream_tasks_test SOURCES downstream_tasks_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_strike_task_test SOURCES strike_task_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_ppo_columns_test SOURCES ppo_columns_test.cpp LIBS mpyr_rl)
mpyr_add_test(rl_ppo_selector_test SOURCES ppo_selector_test.cpp LIBS mpyr_rl)
