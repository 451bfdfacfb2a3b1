//! The evaluator language of Creature Farm.
