#pragma once
// The field as flow pictures draw it (IBFV in hatching/ibfv.hpp and the
// studio's GPU flow): every vertex value scaled to unit length, zeros kept.
//
// Why: a design's field is a sum of basis fields weighted by exp(-d r^2), so
// far from every element its magnitude falls by many orders (and below a
// float's range) while its direction stays well defined. The flow pictures
// advect along the direction and slow down only where the field is short
// against its median, to show the singularities as IBFV does; on the raw
// field that slowed down every region far from the elements, which then
// showed raw noise instead of streaks. Interpolated across a face, unit
// vertex values are short only in faces where the direction turns, i.e. at
// the field's zeros, whatever the magnitude does elsewhere.
#include "vfd/core/field/vector_field.hpp"

namespace vfd {

/// A field on the same mesh whose vertex values are `field`'s divided by their
/// length (a zero value stays zero).
VectorField displayField(const VectorField& field);

}  // namespace vfd
