ka_module(motion DEPS geometry core Eigen3::Eigen)
