//! `design_exports!`: each operation of a design is written once and exported twice, as a method
//! of the `Design` handle (validated once) and as the free function of the same name that takes
//! a `DesignSpec` first and validates it for the one call.
//!
//! ```text
//! design_exports! {
//!     #[doc = " The doc of the free function and of the method."]
//!     fn rust_name as jsName(&self, arg: "TsType", …; optional: "TsType", …) -> "TsReturn" {
//!         … // self.design, each argument a JsValue; returns Result<JsValue, JsError>
//!     }
//! }
//! ```
//!
//! The docs are `#[doc = "…"]` attributes, not `///` comments: a `///` passed through
//! `macro_rules!` reaches wasm-bindgen as a raw string (`r"…"`), which it would copy into the
//! `.d.ts` with its `r"`. Each doc is the free function's and the method's.
//!
//! Arguments after `;` are optional in the TypeScript signature (`arg?: TsType`). `DesignHandle`
//! must be in scope where it is invoked.

macro_rules! design_exports {
    ($(
        $(#[doc = $doc:tt])*
        fn $name:ident as $js:ident(
            &$self:ident $(, $arg:ident: $ty:tt)* $(; $($opt:ident: $oty:tt),+)?
        ) -> $ret:tt $body:block
    )*) => {$(
        #[wasm_bindgen::prelude::wasm_bindgen(js_class = Design)]
        impl DesignHandle {
            $(#[doc = $doc])*
            #[wasm_bindgen(js_name = $js, unchecked_return_type = $ret)]
            pub fn $name(
                &$self,
                $(#[wasm_bindgen(unchecked_param_type = $ty)] $arg: wasm_bindgen::JsValue,)*
                $($(
                    #[wasm_bindgen(unchecked_optional_param_type = $oty)]
                    $opt: wasm_bindgen::JsValue,
                )+)?
            ) -> Result<wasm_bindgen::JsValue, wasm_bindgen::JsError> $body
        }

        $(#[doc = $doc])*
        #[wasm_bindgen::prelude::wasm_bindgen(js_name = $js, unchecked_return_type = $ret)]
        pub fn $name(
            #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: wasm_bindgen::JsValue,
            $(#[wasm_bindgen(unchecked_param_type = $ty)] $arg: wasm_bindgen::JsValue,)*
            $($(
                #[wasm_bindgen(unchecked_optional_param_type = $oty)]
                $opt: wasm_bindgen::JsValue,
            )+)?
        ) -> Result<wasm_bindgen::JsValue, wasm_bindgen::JsError> {
            DesignHandle::new(design)?.$name($($arg,)* $($($opt,)+)?)
        }
    )*};
}

/// `design_exports!` for an operation that does not depend on the design (limits, the nearest
/// solution): the free function takes no `DesignSpec`, and the `Design` method of the same name
/// is there for a caller that holds only a handle.
macro_rules! design_free_exports {
    ($(
        $(#[doc = $doc:tt])*
        fn $name:ident as $js:ident($($arg:ident: $ty:tt),*) -> $ret:tt $body:block
    )*) => {$(
        $(#[doc = $doc])*
        #[wasm_bindgen::prelude::wasm_bindgen(js_name = $js, unchecked_return_type = $ret)]
        pub fn $name(
            $(#[wasm_bindgen(unchecked_param_type = $ty)] $arg: wasm_bindgen::JsValue,)*
        ) -> Result<wasm_bindgen::JsValue, wasm_bindgen::JsError> $body

        #[wasm_bindgen::prelude::wasm_bindgen(js_class = Design)]
        impl DesignHandle {
            $(#[doc = $doc])*
            #[wasm_bindgen(js_name = $js, unchecked_return_type = $ret)]
            pub fn $name(
                &self,
                $(#[wasm_bindgen(unchecked_param_type = $ty)] $arg: wasm_bindgen::JsValue,)*
            ) -> Result<wasm_bindgen::JsValue, wasm_bindgen::JsError> {
                $name($($arg,)*)
            }
        }
    )*};
}
