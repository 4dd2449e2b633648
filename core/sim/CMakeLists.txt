# core/sim: Box2D world, wheel/sway dynamics (CVODE), sensors.
ab_module(sim SOURCES placeholder.cpp DEPS ab_scenario ab_io ab_rng box2d::box2d SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
