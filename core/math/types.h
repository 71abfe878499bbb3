#pragma once
// math/: vector types, rigid transforms and the camera projection of docs/conventions.md.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace linea {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Quat = Eigen::Quaterniond;
using Vec3f = Eigen::Vector3f;

/** A rotation followed by a translation: p' = rotation * p + translation. */
struct RigidTransform {
    Quat rotation = Quat::Identity();
    Vec3 translation = Vec3::Zero();

    Vec3 apply(const Vec3 &p) const { return rotation * p + translation; }
    RigidTransform operator*(const RigidTransform &o) const
    {
        return {rotation * o.rotation, rotation * o.translation + translation};
    }
    RigidTransform inverse() const
    {
        const Quat inv = rotation.conjugate();
        return {inv, -(inv * translation)};
    }
    Mat4 matrix() const
    {
        Mat4 m = Mat4::Identity();
        m.topLeftCorner<3, 3>() = rotation.toRotationMatrix();
        m.topRightCorner<3, 1>() = translation;
        return m;
    }
};

} // namespace linea
