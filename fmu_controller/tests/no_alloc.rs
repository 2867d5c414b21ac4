//! A controller step does not touch the heap (all buffers are preallocated).

mod common;

use common::Inst;
use fmu_controller::{Homeokinesis15, Homeokinetic, HomeokineticParams};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Counts the allocations of the test thread only: libtest's main thread allocates when it
/// first blocks on its result channel, which on a loaded machine can fall into the measured
/// window (seen in CI: 4 foreign allocations).
struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

std::thread_local! {
    static COUNTED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

fn count() {
    if COUNTED.try_with(|c| c.get()).unwrap_or(false) {
        ALLOCS.fetch_add(1, Ordering::SeqCst);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn steps_do_not_allocate() {
    COUNTED.with(|c| c.set(true));
    // The counter sees this thread's allocations (a sanity check that it counts at all).
    let before = ALLOCS.load(Ordering::SeqCst);
    drop(std::hint::black_box(vec![1u8; 16]));
    assert_eq!(ALLOCS.load(Ordering::SeqCst) - before, 1);
    // Plain type, with the ridge path (a_init tiny) and the exact path, both averaging modes.
    for (a_init, avg_out) in [(1.0, false), (1e-9, false), (1.0, true)] {
        let p = HomeokineticParams {
            a_init,
            s4avg: 5,
            s4delay: 2,
            average_outputs: avg_out,
            ..Default::default()
        };
        let mut c = Homeokinetic::new(15, p).unwrap();
        let mut x = vec![0.0; 15];
        let mut y = vec![0.0; 15];
        let before = ALLOCS.load(Ordering::SeqCst);
        for k in 0..200 {
            for (i, xi) in x.iter_mut().enumerate() {
                *xi = 0.7 * y[i] + ((k * 15 + i) as f64).sin() * 0.1;
            }
            c.step(&x, &mut y);
        }
        assert_eq!(
            ALLOCS.load(Ordering::SeqCst) - before,
            0,
            "a_init {a_init} avg_out {avg_out}"
        );
    }
    // Through the Model hooks.
    let mut inst = Inst::<Homeokinesis15>::new(|_| {}).unwrap();
    let v = Homeokinesis15::vars();
    let before = ALLOCS.load(Ordering::SeqCst);
    for k in 0..200 {
        for i in 0..15 {
            let x = 0.7 * inst.values.real(v.outputs.y[i]) + ((k * 15 + i) as f64).sin() * 0.1;
            inst.values.set_real(v.inputs.x[i], x);
        }
        inst.step(0.1);
    }
    assert_eq!(
        ALLOCS.load(Ordering::SeqCst) - before,
        0,
        "do_step allocated"
    );
}
