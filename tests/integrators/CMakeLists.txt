# Integrators family: one small doctest binary per concern.
monopod_test(NAME integrators_order       SOURCES test_order.cpp       LABEL unit)
monopod_test(NAME integrators_adaptive    SOURCES test_adaptive.cpp    LABEL unit)
monopod_test(NAME integrators_trapezoidal SOURCES test_trapezoidal.cpp LABEL unit)
monopod_test(NAME integrators_event       SOURCES test_event.cpp       LABEL unit)
monopod_test(NAME integrators_contact     SOURCES test_contact.cpp     LABEL unit)
monopod_test(NAME integrators_alloc       SOURCES test_alloc.cpp       LABEL alloc)
monopod_test(NAME integrators_stepper     SOURCES test_stepper.cpp     LABEL unit)
