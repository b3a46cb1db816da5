// Links ompl_ext::collision: a disc robot collides with a box it overlaps and not with one it misses.
#include <ompl_ext/collision/PlanarWorld.h>

#include <iostream>

int main()
{
    ompl_ext::collision::PlanarWorld world;
    world.add(ompl_ext::collision::Box{{5.0, 5.0}, {2.0, 2.0}, 0.0});
    const auto body = ompl_ext::collision::PlanarWorld::body(ompl_ext::collision::PlanarRobot::disc(0.5));
    const bool hit = world.collides(body, 5.0, 3.8, 0.0);
    const bool miss = world.collides(body, 5.0, 3.4, 0.0);
    std::cout << "overlapping disc collides: " << hit << ", distant disc collides: " << miss << "\n";
    return hit && !miss ? 0 : 1;
}
