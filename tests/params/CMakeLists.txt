# Reflected parameter sets: set/get/validate by name, messages, JSON and TOML.
find_package(nlohmann_json REQUIRED)
monopod_test(NAME params_reflection SOURCES test_params.cpp LABEL unit LIBS nlohmann_json::nlohmann_json)
