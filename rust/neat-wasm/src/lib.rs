//! The NEAT engine of Creature Farm.
