// The 3-D view: the character's bodies as the server describes them (the "scene" message), posed
// by each "state", on a ground with a grid; the person's input pose beside it as a stick figure;
// a camera that follows the walker. World coordinates are MuJoCo's (metres, z up, x the walking
// direction), so positions and quaternions go into three.js unchanged.
import * as THREE from 'three';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

// the Kinect v2 joints' bones (docs/protocol.md, joint order)
const BONES = [
  [0, 1], [1, 20], [20, 2], [2, 3],
  [20, 4], [4, 5], [5, 6], [6, 7], [7, 21], [6, 22],
  [20, 8], [8, 9], [9, 10], [10, 11], [11, 23], [10, 24],
  [0, 12], [12, 13], [13, 14], [14, 15],
  [0, 16], [16, 17], [17, 18], [18, 19],
];

const CAMERA_OFFSET = new THREE.Vector3(-1.2, -3.6, 0.9);  // m from the followed point
const FOLLOW_RATE = 3.0;    // 1/s: how quickly the camera catches up with the walker
const GROUND_SIZE = 200;    // m; the ground and the grid move along in whole metres
const SHADOW_EXTENT = 3.0;  // m about the walker with shadows

function colour(hex) {
  return new THREE.MeshStandardMaterial({ color: hex, roughness: 0.7, metalness: 0.0 });
}

// a 1 m square of ground with its grid line along two edges, repeated over the ground
function groundMaterial() {
  const size = 128, line = 3;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = '#cfc9bb';
  ctx.fillRect(0, 0, size, size);
  ctx.fillStyle = '#8d877a';
  ctx.fillRect(0, 0, size, line);
  ctx.fillRect(0, 0, line, size);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
  texture.repeat.set(GROUND_SIZE, GROUND_SIZE);
  texture.anisotropy = 8;
  return new THREE.MeshStandardMaterial({ map: texture, roughness: 0.9 });
}

export class SceneView {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xdfe6ee);
    this.scene.fog = new THREE.Fog(0xdfe6ee, 12, 40);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 100);
    this.target = new THREE.Vector3(0, 0, 0.9);
    this.camera.position.copy(this.target).add(CAMERA_OFFSET);
    this.camera.lookAt(this.target);

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 0.9));
    this.sun = new THREE.DirectionalLight(0xffffff, 1.9);
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(1024, 1024);
    const c = this.sun.shadow.camera;
    c.left = c.bottom = -SHADOW_EXTENT;
    c.right = c.top = SHADOW_EXTENT;
    c.near = 0.5;
    c.far = 12;
    this.scene.add(this.sun, this.sun.target);

    // the ground: one metre grid squares drawn into a repeating texture (lines that are part of
    // the ground take its shadows and look the same in every renderer)
    this.ground = new THREE.Mesh(new THREE.PlaneGeometry(GROUND_SIZE, GROUND_SIZE), groundMaterial());
    this.ground.receiveShadow = true;
    this.scene.add(this.ground);

    this.bodies = [];  // one group per body, in the state's order
    this.character = new THREE.Group();
    this.scene.add(this.character);
    this.sceneKey = '';

    const lines = new THREE.BufferGeometry();
    lines.setAttribute('position', new THREE.BufferAttribute(new Float32Array(BONES.length * 6), 3));
    lines.setAttribute('color', new THREE.BufferAttribute(new Float32Array(BONES.length * 6), 3));
    this.stick = new THREE.LineSegments(lines, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.stick.frustumCulled = false;
    this.stick.visible = false;
    const dots = new THREE.BufferGeometry();
    dots.setAttribute('position', new THREE.BufferAttribute(new Float32Array(25 * 3), 3));
    this.joints = new THREE.Points(dots, new THREE.PointsMaterial({ color: 0x1f5fbf, size: 0.05 }));
    this.joints.frustumCulled = false;
    this.joints.visible = false;
    this.scene.add(this.stick, this.joints);

    // the games' objects (state.objects): stones, boxes, bullets, and the sticks or guns held
    this.objects = new THREE.Group();
    this.objectMeshes = [];  // by index in state.objects, rebuilt when kind or size change
    this.scene.add(this.objects);

    this.followed = null;  // the pelvis position of the newest state
    this.lastFrame = performance.now();
    this.resize();
    window.addEventListener('resize', () => this.resize());
  }

  resize() {
    const w = this.canvas.clientWidth || 640, h = this.canvas.clientHeight || 480;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  // builds the character from a "scene" message (again only when its bodies changed)
  setScene(msg) {
    const key = JSON.stringify(msg.bodies);
    if (key === this.sceneKey) return;
    this.sceneKey = key;
    this.character.clear();
    this.bodies = [];
    const skin = colour(0xcc8048), dark = colour(0x8a5a3a);
    for (const body of msg.bodies) {
      const group = new THREE.Group();
      const g = body.geom;
      let mesh;
      const material = /foot|toe|hand/i.test(body.name) ? dark : skin;
      if (g.shape === 'capsule') {
        const from = new THREE.Vector3(...g.from), to = new THREE.Vector3(...g.to);
        const axis = to.clone().sub(from);
        const length = axis.length();
        mesh = new THREE.Mesh(new THREE.CapsuleGeometry(g.radius, length, 6, 14), material);
        mesh.position.copy(from).add(to).multiplyScalar(0.5);
        if (length > 1e-9) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.normalize());
      } else if (g.shape === 'box') {
        const [x, y, z] = g.half_size;
        mesh = new THREE.Mesh(new THREE.BoxGeometry(2 * x, 2 * y, 2 * z), material);
        mesh.position.set(...g.from);
      } else {
        mesh = new THREE.Mesh(new THREE.SphereGeometry(g.radius, 20, 14), material);
        mesh.position.set(...g.from);
      }
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      group.add(mesh);
      group.visible = false;  // until a state places it
      this.character.add(group);
      this.bodies.push(group);
    }
  }

  // poses the character and the stick figure from a "state" message
  setState(state) {
    const pos = state.bodies.pos, quat = state.bodies.quat;
    const n = Math.min(this.bodies.length, pos.length);
    for (let i = 0; i < n; ++i) {
      const b = this.bodies[i], p = pos[i], q = quat[i];
      if (p.includes(null) || q.includes(null)) continue;
      b.position.set(p[0], p[1], p[2]);
      b.quaternion.set(q[1], q[2], q[3], q[0]);  // [w, x, y, z] -> three's (x, y, z, w)
      b.visible = true;
    }
    if (n > 0 && !pos[0].includes(null)) {
      const first = this.followed === null;
      this.followed = new THREE.Vector3(pos[0][0], pos[0][1], 0.9);
      if (first) this.target.copy(this.followed);
    }
    this.setInput(state.input);
    this.setObjects(state.objects || []);
  }

  // one mesh per object: stone and bullet spheres (size[0] the radius), box and gun boxes
  // (half sizes), stick capsules (radius, half length; MuJoCo capsules lie along their z)
  setObjects(objects) {
    const colours = { stone: 0x7d7a74, box: 0xb08850, bullet: 0xd4b21c, gun: 0x303030, stick: 0x6b4a2b };
    objects.forEach((o, i) => {
      const key = `${o.kind}:${o.size.join(',')}`;
      let mesh = this.objectMeshes[i];
      if (!mesh || mesh.userData.key !== key) {
        if (mesh) this.objects.remove(mesh);
        const [a, b, c] = o.size;
        const material = colour(colours[o.kind] ?? 0x999999);
        let geometry;
        if (o.kind === 'box' || o.kind === 'gun') geometry = new THREE.BoxGeometry(2 * a, 2 * b, 2 * c);
        else if (o.kind === 'stick') geometry = new THREE.CapsuleGeometry(a, 2 * b, 4, 10).rotateX(Math.PI / 2);
        else geometry = new THREE.SphereGeometry(a, 16, 12);
        mesh = new THREE.Mesh(geometry, material);
        mesh.castShadow = true;
        mesh.userData.key = key;
        this.objects.add(mesh);
        this.objectMeshes[i] = mesh;
      }
      if (o.pos.includes(null) || o.quat.includes(null)) { mesh.visible = false; return; }
      mesh.position.set(o.pos[0], o.pos[1], o.pos[2]);
      mesh.quaternion.set(o.quat[1], o.quat[2], o.quat[3], o.quat[0]);
      mesh.visible = true;
    });
    for (let i = objects.length; i < this.objectMeshes.length; ++i)
      if (this.objectMeshes[i]) this.objectMeshes[i].visible = false;
  }

  setInput(input) {
    const shown = !!(input && input.present && input.joints);
    this.stick.visible = this.joints.visible = shown;
    if (!shown) return;
    const j = input.joints, tracking = input.tracking || [];
    const lp = this.stick.geometry.attributes.position, lc = this.stick.geometry.attributes.color;
    BONES.forEach(([a, b], k) => {
      for (const [end, joint] of [[0, a], [1, b]]) {
        const p = j[joint] || [0, 0, 0];
        lp.setXYZ(2 * k + end, p[0] ?? 0, p[1] ?? 0, p[2] ?? 0);
        // tracked: blue; inferred: pale blue; not tracked: grey
        const t = Math.min(tracking[a] ?? 2, tracking[b] ?? 2);
        const rgb = t >= 2 ? [0.12, 0.37, 0.75] : t === 1 ? [0.5, 0.68, 0.93] : [0.6, 0.6, 0.6];
        lc.setXYZ(2 * k + end, ...rgb);
      }
    });
    lp.needsUpdate = lc.needsUpdate = true;
    const dp = this.joints.geometry.attributes.position;
    for (let k = 0; k < 25; ++k) dp.setXYZ(k, ...(j[k] || [0, 0, 0]).map((v) => v ?? 0));
    dp.needsUpdate = true;
  }

  // one animation frame: the camera eases after the walker, the light and ground come along
  render() {
    const now = performance.now();
    // not capped: on a slow page (a few frames a second) a capped step let the walker leave the
    // view; the factor below never exceeds 1, so a long pause just lands on the walker
    const dt = Math.max(0, (now - this.lastFrame) / 1000);
    this.lastFrame = now;
    if (this.followed) this.target.lerp(this.followed, 1 - Math.exp(-FOLLOW_RATE * dt));
    this.camera.position.copy(this.target).add(CAMERA_OFFSET);
    this.camera.lookAt(this.target);
    this.sun.position.set(this.target.x - 1.0, this.target.y - 2.0, 5.0);
    this.sun.target.position.set(this.target.x, this.target.y, 0);
    // the ground moves along in whole metres, so its grid stays put under the walker
    this.ground.position.set(Math.round(this.target.x), Math.round(this.target.y), 0);
    this.renderer.render(this.scene, this.camera);
  }
}
