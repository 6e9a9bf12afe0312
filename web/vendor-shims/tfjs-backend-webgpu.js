// Stands in for @tensorflow/tfjs-backend-webgpu, which pose-detection imports for a WebGPU fast
// path; the webcam page runs on the CPU (wasm backend), where that path is never taken.
export const webgpu_util = {};
export class WebGPUBackend {}
