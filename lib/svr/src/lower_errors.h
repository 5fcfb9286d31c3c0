#pragma once
// Private to the SVR layer: the errors of the layers below it, met while reading runs, datasets,
// meshes, images and model files, passed on with their messages as the layer's one exception type.
#include <utility>

#include "auvnet/eval/error.h"
#include "auvnet/geometry/error.h"
#include "auvnet/learn/error.h"
#include "auvnet/svr/error.h"
#include "auvnet/synth/error.h"
#include "auvnet/texture/error.h"

namespace auvnet::svr {

// action() with GeometryError, LearnError, TextureError, EvalError and SynthError rethrown as SvrError.
template <typename Action>
auto rethrown_as_svr_error(Action&& action) -> decltype(action()) {
  try {
    return std::forward<Action>(action)();
  } catch (const geometry::GeometryError& e) {
    throw SvrError(e.what());
  } catch (const learn::LearnError& e) {
    throw SvrError(e.what());
  } catch (const texture::TextureError& e) {
    throw SvrError(e.what());
  } catch (const eval::EvalError& e) {
    throw SvrError(e.what());
  } catch (const synth::SynthError& e) {
    throw SvrError(e.what());
  }
}

}  // namespace auvnet::svr
