/**
 * The stage the creatures stand on: a gradient sky with fog, a ground plane
 * with half-metre and metre grids, a hemisphere fill light and a sun with
 * soft shadows whose box follows what is in view. Also whether WebGL runs
 * on the CPU, which decides how much of this is affordable.
 */
import * as THREE from 'three';

/** Shadow map size in texels (GPU, and software WebGL where every texel costs CPU). */
const SHADOW_MAP_PX = 2048;
const SOFTWARE_SHADOW_MAP_PX = 512;
/** Where the sun stands from the point it lights (m). */
const SUN_OFFSET_M = new THREE.Vector3(6, 10, 4);

const SKY_VERTEX = /* glsl */ `
varying vec3 vDir;
void main() {
  vDir = normalize(position);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
const SKY_FRAGMENT = /* glsl */ `
uniform vec3 topColour;
uniform vec3 horizonColour;
uniform vec3 groundColour;
varying vec3 vDir;
void main() {
  float h = vDir.y;
  vec3 c = h > 0.0 ? mix(horizonColour, topColour, pow(h, 0.55)) : mix(horizonColour, groundColour, pow(-h, 0.4));
  gl_FragColor = vec4(c, 1.0);
  #include <colorspace_fragment>
}`;

/**
 * Whether WebGL runs on the CPU (SwiftShader, llvmpipe): there every pixel
 * and every shadow texel costs CPU time the physics workers need, so the
 * view renders fewer pixels, without MSAA and with a smaller shadow map.
 * Works in the page and in a worker.
 */
export function isSoftwareWebGL(): boolean {
  try {
    // This module is also type-checked for workers (no DOM), hence the indirect `document`.
    const doc = (globalThis as { document?: { createElement(tag: 'canvas'): OffscreenCanvas } }).document;
    const canvas = typeof OffscreenCanvas !== 'undefined' ? new OffscreenCanvas(1, 1) : doc?.createElement('canvas');
    if (!canvas) return false;
    const gl = (canvas.getContext('webgl2') ?? canvas.getContext('webgl')) as
      WebGLRenderingContext | WebGL2RenderingContext | null;
    if (!gl) return false;
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    const renderer = ext ? String(gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)) : String(gl.getParameter(gl.RENDERER));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return /swiftshader|llvmpipe|softpipe|software/i.test(renderer);
  } catch {
    return false;
  }
}

export class Stage {
  readonly sun = new THREE.DirectionalLight(0xfff1dc, 2.4);

  /** Builds the stage into `scene`; `onGround` (the task's world) goes in right above the ground. */
  constructor(
    scene: THREE.Scene,
    private readonly software: boolean,
    onGround: THREE.Object3D,
  ) {
    const sky = new THREE.Mesh(
      new THREE.SphereGeometry(300, 32, 16),
      new THREE.ShaderMaterial({
        vertexShader: SKY_VERTEX,
        fragmentShader: SKY_FRAGMENT,
        side: THREE.BackSide,
        depthWrite: false,
        uniforms: {
          topColour: { value: new THREE.Color(0x3d6fb0) },
          horizonColour: { value: new THREE.Color(0xc9d8e6) },
          groundColour: { value: new THREE.Color(0x4a4f45) },
        },
      }),
    );
    sky.name = 'sky';
    scene.add(sky);
    scene.fog = new THREE.Fog(0xc9d8e6, 40, 160);

    const ground = new THREE.Mesh(
      new THREE.PlaneGeometry(400, 400),
      software
        ? new THREE.MeshLambertMaterial({ color: 0x6d7a5c })
        : new THREE.MeshStandardMaterial({ color: 0x6d7a5c, roughness: 0.95, metalness: 0 }),
    );
    ground.rotation.x = -Math.PI / 2;
    ground.receiveShadow = true;
    ground.name = 'ground';
    scene.add(ground);
    scene.add(onGround);

    // Half-metre lines near the farm only (far away they shimmer), metre lines further out.
    const minor = new THREE.GridHelper(24, 48, 0x5d6a4e, 0x5d6a4e);
    (minor.material as THREE.Material).transparent = true;
    (minor.material as THREE.Material).opacity = 0.35;
    minor.position.y = 0.001;
    const major = new THREE.GridHelper(80, 80, 0x2f3a28, 0x46523b);
    (major.material as THREE.Material).transparent = true;
    (major.material as THREE.Material).opacity = 0.6;
    major.position.y = 0.002;
    scene.add(minor, major);

    const hemi = new THREE.HemisphereLight(0xd6e4ff, 0x4a4233, 1.1);
    scene.add(hemi);
    this.sun.position.copy(SUN_OFFSET_M);
    this.sun.castShadow = true;
    const shadowPx = this.software ? SOFTWARE_SHADOW_MAP_PX : SHADOW_MAP_PX;
    this.sun.shadow.mapSize.set(shadowPx, shadowPx);
    this.sun.shadow.bias = -0.0004;
    this.sun.shadow.normalBias = 0.02;
    this.sun.shadow.radius = 3;
    scene.add(this.sun, this.sun.target);
    this.fitShadow(3);
  }

  /** Sizes the sun's shadow box to cover `radius` metres around the view target. */
  fitShadow(radius: number): void {
    const cam = this.sun.shadow.camera;
    const r = Math.max(1.5, radius);
    cam.left = -r;
    cam.right = r;
    cam.top = r;
    cam.bottom = -r;
    cam.near = 0.5;
    cam.far = 40 + r;
    cam.updateProjectionMatrix();
  }

  /** Lights `centre` (the view was framed on it). */
  aimSun(centre: THREE.Vector3): void {
    this.sun.target.position.copy(centre);
    this.sun.position.copy(centre).add(SUN_OFFSET_M);
  }

  /** Keeps the sun over the followed creature at ground level (`x`, `z`). */
  followSun(x: number, z: number): void {
    this.sun.target.position.set(x, 0, z);
    this.sun.position.set(x + SUN_OFFSET_M.x, SUN_OFFSET_M.y, z + SUN_OFFSET_M.z);
  }
}
