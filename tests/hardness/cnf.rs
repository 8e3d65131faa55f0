//! CNF tools: DIMACS round trips, the solver and counter against brute force.
