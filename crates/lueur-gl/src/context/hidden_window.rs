//! A window that is never shown, for the headless context on Windows.

use std::num::NonZeroIsize;

use raw_window_handle::{RawWindowHandle, Win32WindowHandle};
use windows_sys::Win32::Foundation::HWND;
use windows_sys::Win32::System::LibraryLoader::GetModuleHandleW;
use windows_sys::Win32::UI::WindowsAndMessaging::{
    CreateWindowExW, DestroyWindow, WS_OVERLAPPEDWINDOW,
};

/// The window's width and height, in pixels.
pub(super) const SIDE: u32 = 16;

/// A hidden window of the system's `STATIC` class (no class of its
/// own to register), destroyed when dropped.
pub(super) struct HiddenWindow {
    hwnd: NonZeroIsize,
    instance: NonZeroIsize,
}

impl HiddenWindow {
    /// Makes it, on the calling thread, or says why not.
    pub(super) fn new() -> Result<Self, String> {
        let wide = |s: &str| s.encode_utf16().chain(Some(0)).collect::<Vec<u16>>();
        let (class, title) = (wide("STATIC"), wide("lueur headless"));
        // SAFETY: GetModuleHandleW(null) names this process's module;
        // CreateWindowExW gets two NUL-terminated UTF-16 strings that
        // outlive the call, no parent, menu or creation data, and no
        // WS_VISIBLE, so the window is never shown.
        let (instance, hwnd) = unsafe {
            let instance = GetModuleHandleW(std::ptr::null());
            let hwnd: HWND = CreateWindowExW(
                0,
                class.as_ptr(),
                title.as_ptr(),
                WS_OVERLAPPEDWINDOW,
                0,
                0,
                SIDE as i32,
                SIDE as i32,
                0,
                0,
                instance,
                std::ptr::null(),
            );
            (instance, hwnd)
        };
        match (NonZeroIsize::new(hwnd), NonZeroIsize::new(instance)) {
            (Some(hwnd), Some(instance)) => Ok(Self { hwnd, instance }),
            _ => Err(format!(
                "CreateWindowExW failed: {}",
                std::io::Error::last_os_error()
            )),
        }
    }

    /// Its handle, for glutin.
    pub(super) fn raw(&self) -> RawWindowHandle {
        let mut handle = Win32WindowHandle::new(self.hwnd);
        handle.hinstance = Some(self.instance);
        RawWindowHandle::Win32(handle)
    }
}

impl Drop for HiddenWindow {
    fn drop(&mut self) {
        // SAFETY: the window was made by this value on this thread
        // (GL contexts, and so this value, never leave it).
        unsafe {
            DestroyWindow(self.hwnd.get());
        }
    }
}
