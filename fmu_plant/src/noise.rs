//! Colored sensor noise as LpzRobots adds it.
