//! All-link FK of a loaded URDF allocates nothing per call (a counting
//! global allocator in this test binary).

mod support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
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
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        for _ in 0..100 {
            model.forward_kinematics(&q, &mut data).unwrap();
        }
        let after = ALLOCATIONS.load(Ordering::Relaxed);
        assert_eq!(after - before, 0, "{robot}: allocations in 100 FK calls");
    }
}
