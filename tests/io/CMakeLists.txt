ftc_add_test(io_yaml_node_test SOURCES yaml_node_test.cc LIBS ftc::io)
ftc_add_test(io_json_test SOURCES json_test.cc LIBS ftc::io)
ftc_add_test(io_system_file_test SOURCES system_file_test.cc LIBS ftc::io)
ftc_add_test(io_atomic_write_test SOURCES atomic_write_test.cc LIBS ftc::io)
