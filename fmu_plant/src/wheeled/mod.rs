//! The four-wheeled robot.
