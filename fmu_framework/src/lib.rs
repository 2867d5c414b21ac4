//! The goal-orientation framework FMUs: Preprocessing (N) and Postprocessing (M)
