//! RGBA frame arguments: a `Uint8Array` or `Uint8ClampedArray` checked to
//! hold one frame, and [`Rgba`], which still reads one after wasm memory
//! grows.

use crate::convert::{JsResult, describe};
use js_sys::{Uint8Array, Uint8ClampedArray};
use wasm_bindgen::prelude::*;

/// An RGBA buffer argument: a `Uint8Array` or `Uint8ClampedArray` of exactly
/// `expected` bytes. Returns the bytes as a `Uint8Array` (a view over the same
/// memory for a `Uint8ClampedArray`, which costs one small JS object).
///
/// # Errors
///
/// Throws when `v` is not such an array, or has another length.
pub fn rgba_array(
    name: &str,
    v: &JsValue,
    expected: usize,
    width: u32,
    height: u32,
) -> JsResult<Uint8Array> {
    let array = if let Some(a) = v.dyn_ref::<Uint8Array>() {
        a.clone()
    } else if let Some(a) = v.dyn_ref::<Uint8ClampedArray>() {
        Uint8Array::new_with_byte_offset_and_length(&a.buffer(), a.byte_offset(), a.length())
    } else {
        return Err(JsError::new(&format!(
            "{name} must be a Uint8Array or Uint8ClampedArray of RGBA pixels (such as \
             ImageData.data), not {}",
            describe(v)
        )));
    };
    if array.length() as usize != expected {
        return Err(JsError::new(&format!(
            "{name} has {} bytes but a {width}×{height} frame needs {expected} \
             (width × height × 4 bytes of RGBA)",
            array.length()
        )));
    }
    Ok(array)
}

/// The buffer of the module's memory (replaced when the memory grows).
fn memory_buffer() -> JsValue {
    wasm_bindgen::memory()
        .unchecked_into::<js_sys::WebAssembly::Memory>()
        .buffer()
}

/// A checked RGBA argument that is still readable (and writable) after wasm
/// memory grows, as any allocation may make it do: when the array is a view
/// of wasm memory (such as another object's `frameBuffer()`), growing
/// detaches it, so it is remembered by its offset and made again on use.
pub struct Rgba {
    array: Uint8Array,
    /// The byte offset in wasm memory, when `array` is a view of it.
    in_wasm: Option<u32>,
    /// The checked length, `width × height × 4` bytes.
    len: usize,
}

impl Rgba {
    /// The frame argument `v` (named `rgba` in messages), checked to hold a
    /// `width × height` frame.
    ///
    /// # Errors
    ///
    /// Throws as [`rgba_array`] does.
    pub fn new(v: &JsValue, width: u32, height: u32) -> JsResult<Rgba> {
        let len = width as usize * height as usize * 4;
        let array = rgba_array("rgba", v, len, width, height)?;
        let in_wasm =
            (JsValue::from(array.buffer()) == memory_buffer()).then(|| array.byte_offset());
        Ok(Rgba {
            array,
            in_wasm,
            len,
        })
    }

    /// The array, made again over the current memory if it is a view of
    /// wasm memory; checked to still have the checked length.
    ///
    /// # Errors
    ///
    /// Throws when the array's buffer was detached or resized since it was checked.
    pub fn view(&self) -> JsResult<Uint8Array> {
        let len = self.len;
        let view = match self.in_wasm {
            Some(offset) => {
                Uint8Array::new_with_byte_offset_and_length(&memory_buffer(), offset, len as u32)
            }
            None => self.array.clone(),
        };
        if view.length() as usize == len {
            Ok(view)
        } else {
            // Only JavaScript can detach or shrink a buffer, and none runs
            // here; checked anyway, since copying would panic.
            Err(JsError::new(&format!(
                "rgba now has {} bytes instead of {len}: its ArrayBuffer was detached or \
                 resized while it was being read; pass the frame again",
                view.length()
            )))
        }
    }

    /// The bytes, copied into a new buffer. The allocation may grow wasm
    /// memory, which is why the view is made after it.
    ///
    /// # Errors
    ///
    /// Throws as [`Rgba::view`] does.
    pub fn to_vec(&self) -> JsResult<Vec<u8>> {
        let mut buffer = vec![0u8; self.len];
        self.view()?.copy_to(&mut buffer);
        Ok(buffer)
    }
}
