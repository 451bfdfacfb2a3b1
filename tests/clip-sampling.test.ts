/**
 * The playback check samples a clip's LAST frame at its last key (issue 20):
 * a repeating three.js action wraps `t = duration` to the first key, which
 * made `bench:share` compare an early-ended episode's last frame with its
 * first pose. A node that moves 1 m along x over a 1 s clip, sampled at 11
 * frames with `clipErrors`, must be where the clip puts it at every frame,
 * the end included, and a sample after the clamped end must not stick there.
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { clipErrors, poseAt } from '../scripts/lib/gltf-check.mjs';

function movingNode(): { root: THREE.Object3D; node: THREE.Object3D; clip: THREE.AnimationClip } {
  const root = new THREE.Object3D();
  const node = new THREE.Object3D();
  node.name = 'mover';
  root.add(node);
  const track = new THREE.VectorKeyframeTrack('mover.position', [0, 1], [0, 0, 0, 1, 0, 0]);
  return { root, node, clip: new THREE.AnimationClip('move', 1, [track]) };
}

describe('clip sampling', () => {
  it('reads the last frame at the clip end, not wrapped to the start', () => {
    const { root, node, clip } = movingNode();
    const target = { node, scale: 1, expect: (f: number) => ({ p: [f / 10, 0, 0], q: [0, 0, 0, 1] }) };
    const e = clipErrors(root, clip, 11, 0.1, 1, [target]);
    expect(e.samples).toBe(11);
    expect(e.mm).toBeLessThan(1e-3);
    // Only the end frame: a wrap would put the node at x = 0, 1,000 mm off.
    const last = clipErrors(root, clip, 11, 0.1, 10, [target]);
    expect(last.samples).toBe(2);
    expect(last.mm).toBeLessThan(1e-3);
  });

  it('samples again after the clamped end', () => {
    const { root, node, clip } = movingNode();
    const mixer = new THREE.AnimationMixer(root);
    poseAt(mixer, clip, 1);
    root.updateMatrixWorld(true);
    expect(node.getWorldPosition(new THREE.Vector3()).x).toBeCloseTo(1, 6);
    poseAt(mixer, clip, 0.25);
    root.updateMatrixWorld(true);
    expect(node.getWorldPosition(new THREE.Vector3()).x).toBeCloseTo(0.25, 6);
  });
});
