# Integrators: order against closed forms, adaptive error control, the implicit trapezoidal
# rule, event location, the compliant contact law, the stepper concepts (label unit); no
# allocation (label alloc).
monopod_test(NAME integrators_unit
             SOURCES test_order.cpp test_adaptive.cpp test_trapezoidal.cpp test_event.cpp test_contact.cpp
                     test_stepper.cpp
             LABEL unit)
monopod_test(NAME integrators_alloc SOURCES test_alloc.cpp LABEL alloc)
