alphred_module(estimate SOURCES state_estimator.cc leg_imu_model.cc leg_imu_filter.cc ekf_estimator.cc
               ukf_estimator.cc contact_estimator.cc contact_stage.cc DEPS alphred::model alphred::hal)
