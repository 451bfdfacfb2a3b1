/**
 * The render worker's guards for the skinned view's messages: a model comes
 * with a binding whose sizes are bounded and numbers finite, or both are
 * null; the probe's answer and the statistics' skin fields are checked; a
 * replay holds only a frame it has; world boxes are finite and bounded.
 */
import { describe, expect, it } from 'vitest';
import { MAX_MODEL_BYTES } from '../web/src/protocol/import';
import {
  isMainToRender,
  isRenderToMain,
  isSkinBinding,
  MAX_MERGED_BONES,
  MAX_WORLD_BOXES,
  type SkinBinding,
} from '../web/src/protocol/render';

const bone = { node: 3, merged: [4, 5], translation: [0, -0.1, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] };
const binding: SkinBinding = { unitScale: 0.01, parts: [bone as SkinBinding['parts'][number], null] };

describe('skin binding guard', () => {
  it('accepts a binding and the messages carrying it', () => {
    expect(isSkinBinding(binding)).toBe(true);
    expect(isMainToRender({ type: 'render/skin', model: new ArrayBuffer(8), binding })).toBe(true);
    expect(isMainToRender({ type: 'render/skin', model: null, binding: null })).toBe(true);
    expect(isMainToRender({ type: 'render/skin-shown', on: false })).toBe(true);
    expect(isMainToRender({ type: 'render/skin-probe', id: 4 })).toBe(true);
  });

  it('refuses what the renderer cannot use', () => {
    const with_ = (b: object): unknown => ({ ...binding, parts: [{ ...bone, ...b }] });
    expect(isSkinBinding(with_({ node: -1 }))).toBe(false);
    expect(isSkinBinding(with_({ node: 1.5 }))).toBe(false);
    expect(isSkinBinding(with_({ translation: [0, Number.NaN, 0] }))).toBe(false);
    expect(isSkinBinding(with_({ rotation: [0, 0, 1] }))).toBe(false);
    expect(isSkinBinding(with_({ merged: Array.from({ length: MAX_MERGED_BONES + 1 }, (_, i) => i) }))).toBe(false);
    expect(isSkinBinding({ ...binding, unitScale: 0 })).toBe(false);
    expect(isSkinBinding({ ...binding, parts: [] })).toBe(false);
    expect(isSkinBinding({ ...binding, parts: Array.from({ length: 65 }, () => null) })).toBe(false);
    // A model without a binding (or the reverse) is not a message.
    expect(isMainToRender({ type: 'render/skin', model: new ArrayBuffer(8), binding: null })).toBe(false);
    expect(isMainToRender({ type: 'render/skin', model: null, binding })).toBe(false);
    expect(isMainToRender({ type: 'render/skin', model: 'bytes', binding })).toBe(false);
    expect(isMainToRender({ type: 'render/skin', model: new ArrayBuffer(MAX_MODEL_BYTES + 1), binding })).toBe(false);
  });
});

describe('render → main skin fields', () => {
  const stats = {
    content: 'farm',
    creatures: 64,
    framesRendered: 3,
    poseUpdates: 9,
    drawnPoseUpdates: 8,
    replayClockMs: 1500,
    renderMs: 4,
    software: true,
    skin: 'shown',
    skinNote: '',
    skinMs: 0.2,
    worldBoxes: 6,
  };
  it('checks the statistics and the probe answer', () => {
    expect(isRenderToMain({ type: 'render/stats', stats })).toBe(true);
    expect(isRenderToMain({ type: 'render/stats', stats: { ...stats, skin: 'maybe' } })).toBe(false);
    expect(isRenderToMain({ type: 'render/stats', stats: { ...stats, skinMs: undefined } })).toBe(false);
    expect(isRenderToMain({ type: 'render/stats', stats: { ...stats, worldBoxes: -1 } })).toBe(false);
    expect(isRenderToMain({ type: 'render/stats', stats: { ...stats, drawnPoseUpdates: 1.5 } })).toBe(false);
    expect(isRenderToMain({ type: 'render/stats', stats: { ...stats, replayClockMs: -1 } })).toBe(false);
    expect(isRenderToMain({ type: 'render/skin-probe-result', id: 1, parts: null })).toBe(true);
    expect(
      isRenderToMain({
        type: 'render/skin-probe-result',
        id: 1,
        parts: [{ body: [0, 0, 0, 0, 0, 0, 1], bone: [0, 1, 0, 0, 0, 0, 1], vertex: null }],
      }),
    ).toBe(true);
    expect(
      isRenderToMain({ type: 'render/skin-probe-result', id: 1, parts: [{ body: 'x', bone: null, vertex: null }] }),
    ).toBe(false);
  });
});

describe('replay message', () => {
  const replay = {
    type: 'render/replay',
    poses: new Float32Array(3 * 2 * 7),
    frameCount: 3,
    partCount: 2,
    dtSeconds: 1 / 60,
    species: 0,
  };
  it('plays, or holds a recorded frame', () => {
    expect(isMainToRender(replay)).toBe(true);
    expect(isMainToRender({ ...replay, holdFrame: 0 })).toBe(true);
    expect(isMainToRender({ ...replay, holdFrame: 2 })).toBe(true);
    expect(isMainToRender({ ...replay, holdFrame: 3 })).toBe(false);
    expect(isMainToRender({ ...replay, holdFrame: -1 })).toBe(false);
    expect(isMainToRender({ ...replay, holdFrame: 1.5 })).toBe(false);
    expect(isMainToRender({ ...replay, holdFrame: null })).toBe(false);
  });
});

describe('world message', () => {
  const box = { label: 'step 1', position: [0.875, 0.04, 0], rotation: [0, 0, 0, 1], size: [0.25, 0.08, 2] };
  it('carries finite boxes, at most MAX_WORLD_BOXES', () => {
    expect(isMainToRender({ type: 'render/world', boxes: [] })).toBe(true);
    expect(isMainToRender({ type: 'render/world', boxes: [box] })).toBe(true);
    expect(isMainToRender({ type: 'render/world', boxes: [{ ...box, size: [0.25, Number.NaN, 2] }] })).toBe(false);
    expect(isMainToRender({ type: 'render/world', boxes: [{ ...box, rotation: [0, 0, 1] }] })).toBe(false);
    expect(
      isMainToRender({ type: 'render/world', boxes: Array.from({ length: MAX_WORLD_BOXES + 1 }, () => box) }),
    ).toBe(false);
    expect(isMainToRender({ type: 'render/world', boxes: 'steps' })).toBe(false);
  });
});
