//! All-link FK and the Jacobian of a loaded URDF allocate nothing per call (a counting
//! global allocator in this test binary). Only allocations made on the
//! thread that asked for counting are counted: the test harness allocates on
//! its own threads meanwhile, which made a global count flaky under load.

mod support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    // `const` initialisers: reading them never allocates (no lazy TLS set-up).
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn forward_kinematics_with_a_reused_data_does_not_allocate() {
    for robot in ["panda", "solo12"] {
        let path = support::data(&format!("robots/{robot}.urdf"));
        let model = fwdkin::frontend::urdf::load_file(&path).unwrap();
        let mut data = model.data();
        let q = vec![0.3; model.dof()];
        model.forward_kinematics(&q, &mut data).unwrap();
        ALLOCATIONS.with(|a| a.set(0));
        COUNTING.with(|c| c.set(true));
        for _ in 0..100 {
            model.forward_kinematics(&q, &mut data).unwrap();
        }
        COUNTING.with(|c| c.set(false));
        let count = ALLOCATIONS.with(Cell::get);
        assert_eq!(count, 0, "{robot}: allocations in 100 FK calls");
    }
}

#[test]
fn jacobian_into_and_forward_kinematics_jacobian_do_not_allocate() {
    use fwdkin::jacobian::{Jacobian, Reference};
    for robot in ["panda", "solo12"] {
        let path = support::data(&format!("robots/{robot}.urdf"));
        let model = fwdkin::frontend::urdf::load_file(&path).unwrap();
        let frame = model.deepest_frame(&model.end_effector_frames()).unwrap();
        let mut data = model.data();
        let mut jac = Jacobian::zeros(model.nv());
        let q = vec![0.3; model.dof()];
        let r = Reference::WorldAligned;
        model
            .forward_kinematics_jacobian(&q, frame, r, &mut data, &mut jac)
            .unwrap();
        ALLOCATIONS.with(|a| a.set(0));
        COUNTING.with(|c| c.set(true));
        for _ in 0..100 {
            model
                .forward_kinematics_jacobian(&q, frame, r, &mut data, &mut jac)
                .unwrap();
            model
                .jacobian_into(&q, frame, r, &mut data, &mut jac)
                .unwrap();
        }
        COUNTING.with(|c| c.set(false));
        let count = ALLOCATIONS.with(Cell::get);
        assert_eq!(count, 0, "{robot}: allocations in 100 FK + Jacobian calls");
        // The Jacobian is not all zeros: the calls did run.
        assert!((0..model.nv()).any(|k| jac.column(k) != [0.0; 6]));
    }
}
