import { describe, expect, it } from 'vitest';
import { championGaitFromJson, isChampionGait } from '../web/src/protocol/gait';

/** What `SimEnvironment.championGaitJson()` writes (the run files' `champion.gait`). */
const ENGINE_JSON = JSON.stringify({
  feet: [
    { part: 'shin_fr', step_frequency_hz: 1.25, duty_factor: 0.5 },
    { part: 'shin_bl', step_frequency_hz: 0, duty_factor: 0.97 },
  ],
  step_frequency_hz: 1.25,
  duty_factor: 0.735,
  distance_m: 3.03,
  mean_speed_m_s: 0.303,
  effort_j: 412.5,
  cost_of_transport: null,
});

describe('the champion gait read from the engine', () => {
  it('reads every field into the camelCase form the page posts', () => {
    const g = championGaitFromJson(ENGINE_JSON, 7);
    expect(g).toEqual({
      generation: 7,
      feet: [
        { part: 'shin_fr', stepFrequencyHz: 1.25, dutyFactor: 0.5 },
        { part: 'shin_bl', stepFrequencyHz: 0, dutyFactor: 0.97 },
      ],
      stepFrequencyHz: 1.25,
      dutyFactor: 0.735,
      distanceM: 3.03,
      meanSpeedMS: 0.303,
      effortJ: 412.5,
      costOfTransport: null,
    });
    expect(isChampionGait(g)).toBe(true);
  });

  it('refuses unknown, missing and non-numeric fields, naming them', () => {
    const o = JSON.parse(ENGINE_JSON) as Record<string, unknown>;
    expect(() => championGaitFromJson(JSON.stringify({ ...o, speed: 1 }), 0)).toThrow(/"speed" is not a field/);
    const { effort_j: _drop, ...missing } = o;
    expect(() => championGaitFromJson(JSON.stringify(missing), 0)).toThrow(/"effort_j" is missing/);
    expect(() => championGaitFromJson(JSON.stringify({ ...o, distance_m: 'far' }), 0)).toThrow(
      /"distance_m" must be a finite number/,
    );
    expect(() =>
      championGaitFromJson(JSON.stringify({ ...o, feet: [{ part: 'x', step_frequency_hz: 1 }] }), 0),
    ).toThrow(/"feet\[0\]\.duty_factor" is missing/);
    expect(() => championGaitFromJson('[]', 0)).toThrow(/is missing/);
  });
});
