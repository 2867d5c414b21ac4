//! FMU states of an FMI 3.0 FMU through the system's snapshots (FMI 3.0 section 2.3.8:
//! fmi3GetFMUState, fmi3SetFMUState, fmi3SerializeFMUState, fmi3DeserializeFMUState), in
//! process and isolated: the C test FMU `AllTypes3` (tests/test_fmu3_c, built by `cargo xtask
//! fmus3-c` into target/fmu3-test), alone and as two connected by their Int64 and UInt64
//! variables (the exchanged 64-bit values are part of the system's snapshot).

mod common;
use common::*;
use master::{SystemBuilder, Value};

fn check_restore(isolate: bool) {
    let mut b = SystemBuilder::single_fmu(all_types3());
    b.stop_time(100.0);
    // The 64-bit defaults lie beyond f64's exact integers (2^53); UInt64's beyond i64.
    b.set_text("u_UInt64=18446744073709551615").unwrap();
    if isolate {
        // The child is the master's executable (it serves isolated instances).
        b.isolate(isolate_all());
    }
    let mut sys = b.build().unwrap();
    sys.run_steps(3).unwrap();
    let snap = sys.save_state().unwrap();
    let first = run_recorded(&mut sys, 5);
    // An input changed after the snapshot is part of the restored state too.
    sys.set_value("u_Float64", Value::Real(7.5)).unwrap();
    sys.restore_state(&snap).unwrap();
    assert_eq!(sys.steps(), 3);
    let second = run_recorded(&mut sys, 5);
    assert_eq!(first, second);
    // Scalars of each type and array elements continue from step 3: y = u + p*n.
    assert_eq!(first.column("y_Float64").unwrap()[0], 2.5 + 0.1 * 4.0);
    // The 64-bit integers exactly, wrapping around in the FMU's arithmetic.
    let int64 =
        |n: i64| (-9223372036854775000i64).wrapping_add((-9007199254740993i64).wrapping_mul(n));
    let uint64 = |n: u64| u64::MAX.wrapping_add(9223372036854775809u64.wrapping_mul(n));
    let y_int64 = first.integer_column("y_Int64").unwrap();
    let y_uint64 = first.integer_column("y_UInt64").unwrap();
    for (k, n) in (4..9).enumerate() {
        assert_eq!(y_int64[k], int64(n).into(), "y_Int64 after step {n}");
        assert_eq!(
            y_uint64[k],
            uint64(n as u64).into(),
            "y_UInt64 after step {n}"
        );
    }
    assert_eq!(
        first.integer_column("y_UInt32").unwrap()[0],
        (300000000u32.wrapping_add(4000000000u32.wrapping_mul(4))).into()
    );
    assert_eq!(first.column("y_vec[2]").unwrap()[0], -2.25 + 0.1 * 4.0);
    assert_eq!(first.column("y_mat[1,1]").unwrap()[4], 8.0);
}

#[test]
fn snapshot_of_an_fmi3_fmu_restores_identically() {
    check_restore(false);
}

#[test]
fn snapshot_of_an_isolated_fmi3_fmu_restores_identically() {
    check_restore(true);
}

/// Two AllTypes3 in a system, a's Int64 and UInt64 outputs connected to b's inputs: a snapshot
/// holds the exchanged 64-bit values (the system's integer buffers) and the FMU states; after a
/// restore the same steps give the same exact integers, in process and isolated.
fn check_connected_restore(isolate: bool) {
    let fmu = all_types3();
    let mut b = SystemBuilder::new();
    b.component("a", fmu.clone()).component("b", fmu);
    b.connect("a", "y_Int64", "b", "u_Int64")
        .connect("a", "y_UInt64", "b", "u_UInt64");
    b.set("a", "u_UInt64", Value::Integer(u64::MAX.into())).set(
        "b",
        "p_Int64",
        Value::Integer(i64::MIN.into()),
    );
    b.stop_time(100.0).step_size(0.1);
    if isolate {
        b.isolate(isolate_all());
    }
    let mut sys = b.build().unwrap();
    sys.run_steps(3).unwrap();
    let snap = sys.save_state().unwrap();
    let first = run_recorded(&mut sys, 4);
    sys.restore_state(&snap).unwrap();
    let second = run_recorded(&mut sys, 4);
    assert_eq!(first, second);
    let a_u = first.integer_column("a.y_UInt64").unwrap();
    let b_u = first.integer_column("b.y_UInt64").unwrap();
    let a_i = first.integer_column("a.y_Int64").unwrap();
    let b_i = first.integer_column("b.y_Int64").unwrap();
    let au = |n: u64| u64::MAX.wrapping_add(9223372036854775809u64.wrapping_mul(n));
    for (k, n) in (4..8).enumerate() {
        assert_eq!(a_u[k], au(n).into());
        // Jacobi: b's inputs are a's outputs of the step before, plus b's p*n (64-bit wrap-around).
        let bu = au(n - 1).wrapping_add(9223372036854775809u64.wrapping_mul(n));
        assert_eq!(b_u[k], bu.into());
        if k > 0 {
            let ai = i64::try_from(a_i[k - 1]).unwrap();
            assert_eq!(
                b_i[k],
                ai.wrapping_add(i64::MIN.wrapping_mul(n as i64)).into()
            );
        }
    }
}

#[test]
fn snapshot_of_a_system_with_64_bit_connections_restores_identically() {
    check_connected_restore(false);
}

#[test]
fn snapshot_of_an_isolated_system_with_64_bit_connections_restores_identically() {
    check_connected_restore(true);
}
