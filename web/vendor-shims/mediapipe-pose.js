// Stands in for @mediapipe/pose, which pose-detection imports for its "mediapipe" runtime; the
// webcam page uses the "tfjs" runtime only, so the MediaPipe runtime is not shipped.
export class Pose {
  constructor() {
    throw new Error('the MediaPipe runtime is not shipped; use runtime "tfjs"');
  }
}
