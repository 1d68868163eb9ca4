alphred_module(estimate SOURCES state_estimator.cc contact_estimator.cc DEPS alphred::model alphred::hal)
