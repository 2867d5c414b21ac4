//! The 15-joint hand.
