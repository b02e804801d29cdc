//! A small allocator for the wasm build, in place of the standard library's dlmalloc (which was
//! a twentieth of the release wasm). The page allocates little: its per-frame path allocates
//! nothing, and the rare paths (schemas, messages, an experiment's samples, a CSV export) a few
//! blocks that they soon free. So: power-of-two size classes, each with a free list of the
//! blocks freed in it, carved from wasm memory grown at the top. A block is never split or
//! merged; a freed block serves the next request of its class. Blocks up to 64 KiB are aligned
//! to their size, larger ones to 64 KiB. Growing the top block in place (a CSV string being
//! built) costs no copy. wasm32-unknown-unknown has no threads here: single-threaded by design.

use core::alloc::{GlobalAlloc, Layout};
use core::cell::UnsafeCell;
use core::ptr::null_mut;

const PAGE: usize = 65536;
const MIN_SHIFT: u32 = 4; // 16-byte blocks at least
const CLASSES: usize = 28; // 16 B … 2 GiB

struct Heap {
    /// Next free byte at the top.
    next: usize,
    /// End of the memory grown so far (the top's limit).
    end: usize,
    /// Head of each class's free list (0: empty); a free block holds the next one's address.
    free: [usize; CLASSES],
}

/// The allocator (see the module docs).
pub struct SmallAlloc(UnsafeCell<Heap>);

// SAFETY: the wasm32-unknown-unknown build runs on one thread (no atomics, no shared memory), so
// the heap is never touched concurrently.
unsafe impl Sync for SmallAlloc {}

impl SmallAlloc {
    /// An empty heap; memory is grown on the first allocation.
    pub const fn new() -> SmallAlloc {
        SmallAlloc(UnsafeCell::new(Heap { next: 0, end: 0, free: [0; CLASSES] }))
    }
}

impl Default for SmallAlloc {
    fn default() -> Self {
        SmallAlloc::new()
    }
}

/// Class index and block size of a request; `None` if too large.
fn class_of(layout: Layout) -> Option<(usize, usize)> {
    let size = layout.size().max(layout.align()).max(1 << MIN_SHIFT);
    let block = size.checked_next_power_of_two()?;
    let idx = (block.trailing_zeros() - MIN_SHIFT) as usize;
    (idx < CLASSES && layout.align() <= PAGE).then_some((idx, block))
}

impl Heap {
    /// A fresh block of `block` bytes at the top, growing memory as needed.
    fn carve(&mut self, block: usize) -> *mut u8 {
        let align = block.min(PAGE);
        let mut start = (self.next + align - 1) & !(align - 1);
        if start.checked_add(block).is_none_or(|top| top > self.end) {
            let want = start.saturating_add(block).saturating_sub(self.end.max(start));
            let pages = want.div_ceil(PAGE).max(1) + if self.end == 0 { 1 } else { 0 };
            let old = grow(pages);
            if old == usize::MAX {
                return null_mut();
            }
            let old_end = old * PAGE;
            if old_end != self.end {
                // First use, or memory grown by someone else: start afresh at the old end.
                self.next = old_end;
                start = (old_end + align - 1) & !(align - 1);
            }
            self.end = old_end + pages * PAGE;
            if start + block > self.end {
                // Alignment ate into the new pages: grow once more by what is missing.
                let more = (start + block - self.end).div_ceil(PAGE);
                if grow(more) == usize::MAX {
                    return null_mut();
                }
                self.end += more * PAGE;
            }
        }
        self.next = start + block;
        start as *mut u8
    }
}

#[cfg(target_arch = "wasm32")]
fn grow(pages: usize) -> usize {
    core::arch::wasm32::memory_grow(0, pages)
}

#[cfg(not(target_arch = "wasm32"))]
fn grow(_pages: usize) -> usize {
    usize::MAX
}

// SAFETY: blocks handed out never overlap (each is carved once from the top, or reused from a
// free list after its owner freed it), each is at least `layout.size()` bytes and aligned to
// `layout.align()` (see `class_of` and `carve`); a freed block's first word links the free list,
// which is only read back when the block is handed out again.
unsafe impl GlobalAlloc for SmallAlloc {
    // Not inlined: every allocation site would get a copy (the wasm is meant to be small).
    #[inline(never)]
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let Some((idx, block)) = class_of(layout) else { return null_mut() };
        // SAFETY: single-threaded (see the Sync impl), and no reference into the heap outlives this call.
        let heap = unsafe { &mut *self.0.get() };
        let head = heap.free[idx];
        if head != 0 {
            // SAFETY: `head` is a freed block of this class, at least 16 bytes, aligned to 16.
            heap.free[idx] = unsafe { *(head as *const usize) };
            return head as *mut u8;
        }
        heap.carve(block)
    }

    #[inline(never)]
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        let Some((idx, block)) = class_of(layout) else { return };
        // SAFETY: as in `alloc`.
        let heap = unsafe { &mut *self.0.get() };
        if ptr as usize + block == heap.next {
            // The top block: give it back to the top.
            heap.next = ptr as usize;
            return;
        }
        // SAFETY: `ptr` is a block of this class that its owner no longer uses.
        unsafe { *(ptr as *mut usize) = heap.free[idx] };
        heap.free[idx] = ptr as usize;
    }

    #[inline(never)]
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let Some((old_idx, old_block)) = class_of(layout) else { return null_mut() };
        // SAFETY: the caller guarantees the new layout is valid (GlobalAlloc::realloc contract).
        let new_layout = unsafe { Layout::from_size_align_unchecked(new_size, layout.align()) };
        let Some((new_idx, new_block)) = class_of(new_layout) else { return null_mut() };
        if new_idx == old_idx {
            return ptr;
        }
        // SAFETY: as in `alloc`.
        let heap = unsafe { &mut *self.0.get() };
        let at = ptr as usize;
        if new_block > old_block && at + old_block == heap.next && at % new_block.min(PAGE) == 0 {
            // The top block grows in place (a string or vector being built).
            if at + new_block <= heap.end {
                heap.next = at + new_block;
                return ptr;
            }
            let pages = (at + new_block - heap.end).div_ceil(PAGE);
            let old = grow(pages);
            if old != usize::MAX && old * PAGE == heap.end {
                heap.end += pages * PAGE;
                heap.next = at + new_block;
                return ptr;
            }
            if old != usize::MAX {
                heap.end = old * PAGE + pages * PAGE;
                heap.next = old * PAGE;
            }
        }
        // SAFETY: the GlobalAlloc contract, forwarded.
        let fresh = unsafe { self.alloc(new_layout) };
        if !fresh.is_null() {
            // SAFETY: both blocks are live, distinct, and at least min(old, new) bytes long.
            unsafe { core::ptr::copy_nonoverlapping(ptr, fresh, layout.size().min(new_size)) };
            // SAFETY: `ptr` was allocated with `layout` and is no longer used.
            unsafe { self.dealloc(ptr, layout) };
        }
        fresh
    }
}
