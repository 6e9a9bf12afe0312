// Stands in for node's modules (fs, os, path, perf_hooks), which the TF.js wasm backend's module
// imports for node but never uses in a browser.
export default {};
