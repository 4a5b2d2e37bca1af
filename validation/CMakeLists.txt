# Diagnostics for the validation studies (docs/validation.md); not part of the tests.
add_executable(riverbed_profile riverbed_profile.cpp)
target_link_libraries(riverbed_profile PRIVATE ys_engine)
add_executable(shear_profile shear_profile.cpp)
target_link_libraries(shear_profile PRIVATE ys_engine)
