#include "core/sim/physics.hpp"

#include <box2d/box2d.h>

#include "core/sim/epuck_model.hpp"

namespace sms::sim {

namespace {

// Box2D is tuned for bodies of 0.1 to 10 units and keeps a 2 x 0.005-unit skin on polygons;
// in metres a 1 cm wall would collide as 3 cm thick. One unit is a decimetre here.
constexpr double kUnitsPerMetre = 10;

b2Vec2 to_box2d(const Vec2& p) { return {static_cast<float>(p.x() * kUnitsPerMetre), static_cast<float>(p.y() * kUnitsPerMetre)}; }

}  // namespace

PhysicsWorld::PhysicsWorld(const StaticScene& scene, const std::vector<Pose>& start)
    : world_(std::make_unique<b2World>(b2Vec2(0, 0))) {
  b2BodyDef ground_def;
  b2Body* ground = world_->CreateBody(&ground_def);
  for (const StaticBox& box : scene.boxes()) {
    b2PolygonShape shape;
    const OrientedRect& r = box.footprint;
    shape.SetAsBox(static_cast<float>(r.width / 2 * kUnitsPerMetre), static_cast<float>(r.height / 2 * kUnitsPerMetre),
                   to_box2d(r.center), static_cast<float>(r.angle));
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.friction = static_cast<float>(epuck_model::kFriction);
    ground->CreateFixture(&fixture);
  }
  const double radius = epuck_model::kRadius * kUnitsPerMetre;
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(radius);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = static_cast<float>(epuck_model::kMass / (kPi * radius * radius));
  fixture.friction = static_cast<float>(epuck_model::kFriction);
  fixture.restitution = 0;
  for (const Pose& pose : start) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = to_box2d(pose.position);
    def.angle = static_cast<float>(pose.heading);
    b2Body* body = world_->CreateBody(&def);
    body->CreateFixture(&fixture);
    bodies_.push_back(body);
  }
  wheels_.assign(start.size(), {0, 0});
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::set_wheels(std::size_t robot, double left, double right) { wheels_[robot] = {left, right}; }

// Differential drive: the wheels impose the body's velocity; contacts then correct it.
void PhysicsWorld::apply_wheels() {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const auto [left, right] = wheels_[i];
    b2Body* body = bodies_[i];
    const double speed = (left + right) / 2 * kUnitsPerMetre;
    const double turn = (right - left) / epuck_model::kInterWheel;
    const float angle = body->GetAngle();
    body->SetLinearVelocity({static_cast<float>(speed * std::cos(angle)), static_cast<float>(speed * std::sin(angle))});
    body->SetAngularVelocity(static_cast<float>(turn));
  }
}

void PhysicsWorld::advance(double dt, int substeps) {
  const float h = static_cast<float>(dt / substeps);
  for (int s = 0; s < substeps; ++s) {
    apply_wheels();
    world_->Step(h, 8, 3);
  }
}

Pose PhysicsWorld::pose(std::size_t robot) const {
  const b2Body* body = bodies_[robot];
  const b2Vec2 p = body->GetPosition();
  return {Vec2{p.x / kUnitsPerMetre, p.y / kUnitsPerMetre}, body->GetAngle()};
}

}  // namespace sms::sim
