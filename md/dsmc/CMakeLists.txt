# Direct simulation Monte Carlo of the homogeneous Boltzmann-Enskog equation (haff::md::dsmc).
target_sources(haff_md_core PRIVATE simulation.cpp)
