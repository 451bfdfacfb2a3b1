/** The part of npm `gltf-validator` (Khronos, compiled from Dart; no types shipped) the tests use. */
declare module 'gltf-validator' {
  export interface ValidationReport {
    issues: {
      numErrors: number;
      numWarnings: number;
      messages: Array<{ code: string; message: string; severity: number; pointer?: string }>;
    };
  }
  export function validateBytes(
    data: Uint8Array,
    options?: { uri?: string; maxIssues?: number; format?: 'glb' | 'gltf' },
  ): Promise<ValidationReport>;
}
