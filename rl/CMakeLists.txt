# rl/: rollout storage of semi-Markov transitions, SMDP GAE, the PPO loss and update, the batched
# environment interface and a small engine control task used to test that PPO learns.
add_library(mpyr_rl STATIC
  action_interface.cpp config_text.cpp gae.cpp gaussian_policy.cpp humanoid_env.cpp progress_bar.cpp run_loop.cpp ppo_learner.cpp tracking_evaluator.cpp imitation_loss.cpp pd_action.cpp pendulum_balance.cpp ppo.cpp ppo_config.cpp ppo_loss.cpp
  rollout_storage.cpp stand_task.cpp tracking_task.cpp downstream_task.cpp speed_task.cpp reach_task.cpp strike_task.cpp task_evaluator.cpp option_likelihood.cpp reference_switch.cpp
)
target_link_libraries(mpyr_rl PUBLIC mpyr_options mpyr_nn mpyr_engine mpyr_humanoid PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
