// Shorthand for building test documents with glTF-Transform: accessors, meshes, animation channels.
import { Document } from '../../../js/gltf_transform.mjs';

const TYPE_BY_PATH = { translation: 'VEC3', rotation: 'VEC4', scale: 'VEC3', weights: 'SCALAR' };

export class Builder {
  constructor() {
    this.doc = new Document();
    this.buffer = this.doc.createBuffer();
    this.scene = this.doc.createScene('scene');
    this.doc.getRoot().setDefaultScene(this.scene);
  }
  accessor(type, array, { normalized = false, sparse = false } = {}) {
    return this.doc.createAccessor().setType(type).setArray(array).setBuffer(this.buffer)
      .setNormalized(normalized).setSparse(sparse);
  }
  // A one-primitive mesh from {position, normal, uv?, indices?} plus extra attributes; targets:
  // [{name, POSITION, NORMAL, ...}].
  mesh(name, geometry, { material, mode, attributes = {}, targets = [], weights } = {}) {
    const prim = this.doc.createPrimitive().setAttribute('POSITION', this.accessor('VEC3', geometry.position));
    if (geometry.normal) prim.setAttribute('NORMAL', this.accessor('VEC3', geometry.normal));
    if (geometry.uv) prim.setAttribute('TEXCOORD_0', this.accessor('VEC2', geometry.uv));
    if (geometry.indices) prim.setIndices(this.accessor('SCALAR', geometry.indices));
    for (const [semantic, accessor] of Object.entries(attributes)) prim.setAttribute(semantic, accessor);
    if (material) prim.setMaterial(material);
    if (mode !== undefined) prim.setMode(mode);
    for (const { name: targetName, ...attributesOfTarget } of targets) {
      // target names are written to mesh.extras.targetNames (Blender names its shape keys so)
      const t = this.doc.createPrimitiveTarget(targetName);
      for (const [semantic, accessor] of Object.entries(attributesOfTarget)) t.setAttribute(semantic, accessor);
      prim.addTarget(t);
    }
    const mesh = this.doc.createMesh(name).addPrimitive(prim);
    if (weights) mesh.setWeights(weights);
    return mesh;
  }
  material(name, baseColor, extra = (m) => m) {
    return extra(this.doc.createMaterial(name).setBaseColorFactor(baseColor).setRoughnessFactor(0.7));
  }
  node(name, { parent, mesh, translation, rotation, scale, camera } = {}) {
    const node = this.doc.createNode(name);
    if (mesh) node.setMesh(mesh);
    if (camera) node.setCamera(camera);
    if (translation) node.setTranslation(translation);
    if (rotation) node.setRotation(rotation);
    if (scale) node.setScale(scale);
    (parent ?? this.scene).addChild(node);
    return node;
  }
  animation(name) {
    return this.doc.createAnimation(name);
  }
  // One channel on `node.path` with its own sampler. values: flat numbers, or an output accessor
  // (for quantized outputs). CUBICSPLINE values are [in-tangent, value, out-tangent] per key.
  channel(animation, node, path, interpolation, times, values) {
    const output = Array.isArray(values) ? this.accessor(TYPE_BY_PATH[path], new Float32Array(values)) : values;
    const sampler = this.doc.createAnimationSampler().setInput(this.accessor('SCALAR', new Float32Array(times)))
      .setOutput(output).setInterpolation(interpolation);
    animation.addSampler(sampler).addChannel(
      this.doc.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler));
  }
  perspectiveCamera(name, yfovDegrees, { aspect = 16 / 9, znear = 0.1, zfar = 100 } = {}) {
    return this.doc.createCamera(name).setType('perspective').setYFov((yfovDegrees * Math.PI) / 180)
      .setAspectRatio(aspect).setZNear(znear).setZFar(zfar);
  }
  orthographicCamera(name, ymag, { aspect = 16 / 9, znear = 0.1, zfar = 100 } = {}) {
    return this.doc.createCamera(name).setType('orthographic').setXMag(ymag * aspect).setYMag(ymag)
      .setZNear(znear).setZFar(zfar);
  }
}
