# Compile-fail tests: each source must not compile with -DMONOPOD_FAILTEST and must say why
# in one line. They run the compiler at test time (label failtest).
set(failtest_flags "-fmessage-length=0 -fdiagnostics-color=never -I${PROJECT_SOURCE_DIR}/include -I${EIGEN3_INCLUDE_DIR} -I${CMAKE_CURRENT_SOURCE_DIR}/../core")
function(monopod_failtest name expect names)
  add_test(NAME failtest:${name}
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${failtest_flags}"
                   -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp "-DEXPECT=${expect}" "-DNAMES=${names}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_failtest.cmake)
  set_tests_properties(failtest:${name} PROPERTIES LABELS failtest)
endfunction()

monopod_failtest(missing_signal "static assertion failed: monopod: missing signal"
                 "signal_is_provided<toy::PdLaw, monopod::signal<monopod::tag::dq, 1> >")
monopod_failtest(size_mismatch "static assertion failed: monopod: size mismatch"
                 "signal_sizes_agree<toy::PdLaw, monopod::signal<monopod::tag::q, 1>, monopod::signal<monopod::tag::q, 2> >")
monopod_failtest(algebraic_loop "static assertion failed: monopod: algebraic loop: .*, close the loop through monopod::UnitDelay"
                 "no_algebraic_loop<failtest::UsesTorque, monopod::signal<monopod::tag::tau, 1>, failtest::ScaledPd>")
monopod_failtest(undeclared_port "static assertion failed: monopod: undeclared port"
                 "port_is_declared<failtest::Sneaky")
monopod_failtest(duplicate_output "static assertion failed: monopod: duplicate output"
                 "single_producer<toy::PdLaw, toy::PdLaw")
monopod_failtest(missing_feedthrough "static assertion failed: monopod: block concept: a block must declare `static constexpr bool direct_feedthrough`"
                 "block_declares_direct_feedthrough<failtest::Forgetful>")
monopod_failtest(missing_initial_state "static assertion failed: monopod: block concept: a block must have `state initial_state\\(\\) const`"
                 "block_has_initial_state<failtest::Stateless>")
monopod_failtest(integrator_size "static assertion failed: monopod: integrator size"
                 "integrator_sized_for_loop<monopod::integrators::Rk4<3")
monopod_failtest(rename_missing_port "static assertion failed: monopod: rename: the block has no port"
                 "block_has_port_to_rename<toy::PdLaw, monopod::signal<monopod::tag::ddq, 1> >")
monopod_failtest(rename_to_existing "static assertion failed: monopod: rename: the new tag is already"
                 "renamed_tag_is_new<toy::PdLaw, monopod::tag::q>")
monopod_failtest(block_lookup "static assertion failed: monopod: block lookup"
                 "chain_holds_block_once<monopod::UnitDelay<monopod::signal<monopod::tag::q, 1>")
monopod_failtest(controller_input "static assertion failed: monopod: Controller: the chain does not read this signal"
                 "controller_reads_signal<monopod::Controller<toy::PdLaw>, monopod::signal<monopod::tag::ddq, 1> >")
monopod_failtest(scalar_mismatch "static assertion failed: monopod: scalar mismatch"
                 "scalars_agree<monopod::UnitDelay<monopod::signal<monopod::tag::tau, 1>, float>, float, double>")
monopod_failtest(duplicate_bus_signal "static assertion failed: monopod: duplicate signal"
                 "signals_are_unique<monopod::bus<double, monopod::signal<monopod::tag::q, 1>, monopod::signal<monopod::tag::q, 2> >")
monopod_failtest(model_missing_mass_matrix "static assertion failed: monopod: robot model: missing mass_matrix\\(q\\)"
                 "check_robot_model() [with M = failtest::PointMass];ContactPlant<failtest::PointMass>")
monopod_failtest(model_missing_sense "static assertion failed: monopod: contact plant: the model needs sense\\(q, v, F, y\\)"
                 "check_contact_plant_model() [with M = failtest::PointMass];ContactPlant<failtest::PointMass>")
monopod_failtest(stepper_concept "static assertion failed: monopod: stepper concept"
                 "stepper_has_step<failtest::IntEuler>")
monopod_failtest(switch_outputs "static assertion failed: monopod: Switch: the two branches must write the same signals"
                 "switch_branches_write_the_same_signals<monopod::Chain<toy::PdLaw>, monopod::Chain<monopod::UnitDelay<monopod::signal<monopod::tag::q, 1>")
monopod_failtest(controller_continuous "static assertion failed: monopod: Controller: a sampled controller holds discrete blocks only"
                 "sampled_controller_has_no_continuous_state<monopod::Chain<failtest::Integral> >")
monopod_failtest(block_name_lookup "static assertion failed: monopod: block lookup: the chain must hold exactly one block of the name"
                 "chain_holds_block_named_once<monopod::Chain<failtest::NamedLaw>")
monopod_failtest(optional_input_loop "static assertion failed: monopod: algebraic loop: .*, close the loop through monopod::UnitDelay"
                 "no_algebraic_loop<failtest::ReadsIfThere, monopod::signal<failtest::shared, 1>, failtest::Publishes>")
monopod_failtest(plant_state_size "static assertion failed: monopod: plant concept: a plant must declare `static constexpr int state_size`"
                 "plant_declares_state_size<failtest::Sizeless>")
