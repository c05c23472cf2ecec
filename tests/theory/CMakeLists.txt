haff_add_gtest(haff-test-theory
  SOURCES test_statics.cpp test_sonine.cpp test_haff_law.cpp test_temperature_ode.cpp test_steady_state.cpp
          test_vacf.cpp test_transport.cpp test_stability.cpp test_second_sonine.cpp test_structure.cpp
          test_rough_spheres.cpp test_rough_sonine.cpp
          test_viscoelastic_restitution.cpp test_viscoelastic.cpp test_shear.cpp
          test_mixture_statics.cpp test_mixture_rates.cpp test_mixture.cpp
  LIBS haff::theory GSL::gsl Eigen3::Eigen)
# At the library's level (theory/CMakeLists.txt): the test's own Eigen code would otherwise be
# merged with the library's at link time.
haff_build_at_portable_level(haff-test-theory)

# `haff theory` end to end: the JSON keys other tools rely on, array lengths and errors.
function(haff_theory_cli_test name)
  cmake_parse_arguments(ARG "EXPECT_FAIL" "ERROR_REGEX" "ARGS;NUMBERS;ARRAYS;EQUALS;NULLS" ${ARGN})
  string(REPLACE ";" "\\;" args "${ARG_ARGS}")
  string(REPLACE ";" "\\;" nulls "${ARG_NULLS}")
  string(REPLACE ";" "\\;" numbers "${ARG_NUMBERS}")
  string(REPLACE ";" "\\;" arrays "${ARG_ARRAYS}")
  string(REPLACE ";" "\\;" equals "${ARG_EQUALS}")
  add_test(NAME app.theory.${name}
           COMMAND ${CMAKE_COMMAND} -DHAFF=$<TARGET_FILE:haff> -DARGS=${args} -DNUMBERS=${numbers} -DARRAYS=${arrays}
                   -DEQUALS=${equals} -DNULLS=${nulls} -DEXPECT_FAIL=${ARG_EXPECT_FAIL} -DERROR_REGEX=${ARG_ERROR_REGEX}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_json_check.cmake)
  set_tests_properties(app.theory.${name} PROPERTIES LABELS app TIMEOUT 60)
endfunction()

haff_theory_cli_test(steady_json
  ARGS theory steady --d 3 --n 0.02 --r 0.8 --A 0.001 --N 500000 --json
  NUMBERS Ts Ts_maxwellian a2 relaxation_rate_tau omega_Ts mean_free_time)
haff_theory_cli_test(ode_json
  ARGS theory ode --r 0.9 --T0 1 --A 0.001 --tau 0:1000:100 --json
  ARRAYS tau=11 T=11 t=11 T_closed_form=11
  NUMBERS tau.10 T.10 t.10 Ts)
haff_theory_cli_test(vacf_json
  ARGS theory vacf --r 0.8 --model hard-sphere --tau-w 0,10,50 --tau 0:300:10 --json
  NUMBERS gamma gamma_maxwellian gamma_initial_slope curves.0.C.0 curves.2.t.0
  ARRAYS curves=3 curves.0.tau=31 curves.1.C=30 curves.2.C_normalised=26 curves.2.t=26)
haff_theory_cli_test(stability_json
  ARGS theory stability --r 0.8 --n 0.02 --L 292.4 --json
  NUMBERS L_c_shear L_c_heat k_c_shear box.shear_growth_rate_per_collision
  EQUALS box.shear_unstable=ON unstable=ON)
haff_theory_cli_test(structure_json
  ARGS theory structure --d 3 --n 0.02 --r 0.8 --A 0.001 --N 500000 --json
  NUMBERS xi_perp xi_par k_min cooling.rate_per_collision
  ARRAYS k=24 S=24 S_par=24 S_perp=24)
haff_theory_cli_test(stability_stable_box
  ARGS theory stability --r 0.95 --n 0.02 --L 292.4 --json
  EQUALS unstable=OFF)
haff_theory_cli_test(a2_json
  ARGS theory a2 --d 2 --r 0.8:0.95:0.05 --json
  ARRAYS rows=4
  NUMBERS rows.0.hcs_linear rows.3.white_noise_nonlinear)
haff_theory_cli_test(haff_json
  ARGS theory haff --r 0.9 --t 0,10,1000 --json
  ARRAYS tau=3 T=3
  NUMBERS t0 eps_tau)
haff_theory_cli_test(table_json
  ARGS theory table --json
  ARRAYS rows=4
  NUMBERS rows.0.Ts rows.0.L_c_shear rows.3.gamma)
haff_theory_cli_test(rough_json
  ARGS theory rough --d 3 --r 0.8 --beta 0.4 --q 0.4 --tau 0:50:10 --json
  NUMBERS T_rot_over_T_tr T_rot_over_T_tr_heated cooling_rate relaxation_rate T_tr_heated T_rot.5
          T_rot_over_T_tr_sonine a20_sonine a02_sonine a11_sonine cooling_rate_sonine vacf_rate
          spin_autocorrelation_rate
  ARRAYS tau=6 t=6 T_tr=6 T_rot=6)
haff_theory_cli_test(rough_rejects_beta
  ARGS theory rough --r 0.8 --beta 1.5 EXPECT_FAIL ERROR_REGEX "beta = 1.5 is outside \\[-1, 1\\]")
haff_theory_cli_test(viscoelastic_json
  ARGS theory viscoelastic --b 0.1 --t-min 1 --t-max 1e6 --per-decade 2 --json
  ARRAYS t=14 T=14 a2=14 tau=14 T_leading_order=14
  NUMBERS late_exponent asymptotic_exponent delta0 t0_leading_order T.13 a2.13)
haff_theory_cli_test(viscoelastic_heated_json
  ARGS theory viscoelastic --b 0.1 --A 0.001 --t 0,10,100 --json
  ARRAYS t=3 T=3 a2=3
  NUMBERS steady.T steady.a2 late_exponent)
haff_theory_cli_test(viscoelastic_rejects_negative_b
  ARGS theory viscoelastic --b -1 EXPECT_FAIL ERROR_REGEX "material constant b = -1")
haff_theory_cli_test(mixture_json
  ARGS theory mixture --d 3 --n 0.02 --mass-ratio 4 --size-ratio 1 --x1 0.5 --r11 0.8 --r22 0.8 --r12 0.8
       --A 0.001 --json
  NUMBERS temperature_ratio_hcs temperature_ratio_heated_force temperature_ratio_heated_velocity cooling_rate
          cooling_rate_t T1_heated_force T2_heated_force T1_heated_velocity T2_heated_velocity
          temperature_ratio_hcs_sonine temperature_ratio_heated_force_sonine temperature_ratio_heated_velocity_sonine
          cooling_rate_sonine a2_1_hcs_sonine a2_2_hcs_sonine T1_heated_force_sonine chi_12 inputs.mass_ratio)
haff_theory_cli_test(mixture_2d_size_ratio_json
  ARGS theory mixture --d 2 --n 0.05 --mass-ratio 2 --size-ratio 2 --x1 0.3 --r 0.5 --r12 0.75 --N 1000 --json
  NUMBERS temperature_ratio_hcs temperature_ratio_heated_force T2_heated_velocity chi_11 chi_22
  EQUALS r12=0.75 r11=0.5 inputs.d=2)
# The elastic control: equipartition exactly in the cooling state and in both heated states.
haff_theory_cli_test(mixture_elastic_is_at_equipartition
  ARGS theory mixture --mass-ratio 4 --size-ratio 2 --x1 0.2 --r 1 --json
  EQUALS temperature_ratio_hcs=1.0 temperature_ratio_heated_force=1.0 temperature_ratio_heated_velocity=1.0
         temperature_ratio_hcs_sonine=1.0)
haff_theory_cli_test(mixture_rejects_missing_restitution
  ARGS theory mixture --r11 0.9 --r12 0.9 EXPECT_FAIL ERROR_REGEX "--r22")
haff_theory_cli_test(mixture_rejects_fraction
  ARGS theory mixture --r 0.9 --x1 1.5 EXPECT_FAIL ERROR_REGEX "x_1 = 1.5")
haff_theory_cli_test(mixture_rejects_restitution
  ARGS theory mixture --r 0.9 --r12 1.2 EXPECT_FAIL ERROR_REGEX "r_12 = 1.2 is outside")
haff_theory_cli_test(shear_json
  ARGS theory shear --d 3 --r 0.7 --json
  NUMBERS a_star P_xx P_yy P_zz P_xy eta_star zeta_star kinetic.P_xy pressure N1 N2 energy_balance_residual a2
          eta_navier_stokes eta_navier_stokes_second_sonine chi inputs.n
  NULLS steady viscous_heating inputs.a
  EQUALS model=grad density_model=enskog inputs.d=3)
haff_theory_cli_test(shear_2d_steady_json
  ARGS theory shear --d 2 --r 0.5 --n 0.05 --model grad-nonlinear --density-model chi --a 0.01 --json
  NUMBERS a_star P_xx P_yy P_xy eta_star zeta_star steady.T steady.nu_0 steady.eta_0 steady.P_xy steady.zeta
  NULLS P_zz N2 kinetic.P_zz
  EQUALS model=grad-nonlinear density_model=chi)
haff_theory_cli_test(shear_bgk_viscous_heating_json
  ARGS theory shear --d 3 --r 1 --model bgk --a 0.001 --T 1 --json
  NUMBERS a2 viscous_heating.dT_dt viscous_heating.dT_dt_second_sonine viscous_heating.eta viscous_heating.a_star
  NULLS steady)
haff_theory_cli_test(shear_rejects_model
  ARGS theory shear --r 0.7 --model burnett EXPECT_FAIL ERROR_REGEX "--model burnett is not one of grad, grad-nonlinear, bgk")
haff_theory_cli_test(shear_rejects_density_model
  ARGS theory shear --r 0.7 --density-model dense EXPECT_FAIL ERROR_REGEX "--density-model dense is not one of")
haff_theory_cli_test(shear_rejects_negative_rate
  ARGS theory shear --r 0.7 --a -1 EXPECT_FAIL ERROR_REGEX "shear rate --a = -1")
haff_theory_cli_test(shear_temperature_needs_rate
  ARGS theory shear --r 0.7 --T 1 EXPECT_FAIL ERROR_REGEX "--T requires --a")
haff_theory_cli_test(rejects_restitution_above_one
  ARGS theory steady --r 1.5 --json EXPECT_FAIL ERROR_REGEX "r = 1.5 is outside \\(0, 1\\]")
haff_theory_cli_test(rejects_close_packing
  ARGS theory steady --r 0.8 --n 2 EXPECT_FAIL ERROR_REGEX "close packing")
haff_theory_cli_test(rejects_dimension
  ARGS theory stability --r 0.8 --d 4 EXPECT_FAIL ERROR_REGEX "d = 4")
haff_theory_cli_test(rejects_negative_temperature
  ARGS theory ode --r 0.8 --T0 -1 EXPECT_FAIL ERROR_REGEX "initial temperature T0")
haff_theory_cli_test(rejects_bad_range
  ARGS theory ode --r 0.8 --tau 0:10 EXPECT_FAIL ERROR_REGEX "start:stop:step")
haff_theory_cli_test(rejects_unsorted_tau
  ARGS theory ode --r 0.8 --tau 5,1 EXPECT_FAIL ERROR_REGEX "ascending")
haff_theory_cli_test(rejects_unknown_model
  ARGS theory vacf --r 0.8 --model gaussian EXPECT_FAIL ERROR_REGEX "--model gaussian")


# Rough spheres in the event-driven engine against this theory (fixed seeds, a few seconds).
haff_add_gtest(haff-test-theory-rough-edmd
  SOURCES test_rough_edmd.cpp
  LIBS haff::theory haff::md_core GSL::gsl
  LABELS statistical)

haff_add_subdirectories()
