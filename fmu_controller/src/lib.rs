//! Homeokinetic controller FMUs (Homeokinesis1, Homeokinesis15) and the Primitives4 counter-example
