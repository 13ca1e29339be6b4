// @ts-check
// The facade's unit factors (re-exported by kinematics/wasm.js, the facade): the one place that
// defines how many radians a degree is. A module of its own, without imports, so that pure
// modules (share/state.js, tested in node without the wasm package) convert with the same
// numbers as the rest of the page. tests/web/units.test.mjs checks no other file of web/src
// defines or applies its own degree factor.

/** Radians per degree: the facade's one conversion factor. */
export const DEG = Math.PI / 180;
/** @param {number} deg */
export const toRad = (deg) => deg * DEG;
/** @param {number} rad */
export const toDeg = (rad) => rad / DEG;
/** Square degrees per square radian (slice areas). */
export const DEG_AREA = (180 / Math.PI) ** 2;
/** Cubic degrees per cubic radian (workspace volumes). */
export const DEG_VOLUME = (180 / Math.PI) ** 3;
