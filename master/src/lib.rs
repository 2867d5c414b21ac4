//! FMI 2.0 CS master library.
