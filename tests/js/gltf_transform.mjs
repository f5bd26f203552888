// glTF-Transform as installed in tests/js/node_modules, for scripts that live elsewhere in tests/
// (Node resolves bare imports from the importing file's folder upwards, so tests/gltf/generators/
// imports this file instead of '@gltf-transform/core').
export * from '@gltf-transform/core';
export { KHRLightsPunctual, Light } from '@gltf-transform/extensions';
