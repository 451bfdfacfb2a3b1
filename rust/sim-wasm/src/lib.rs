//! Creatures, worlds, sensors, motors and evaluators on Rapier.
