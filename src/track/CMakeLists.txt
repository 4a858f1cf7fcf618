ka_module(track DEPS geometry core Eigen3::Eigen)
