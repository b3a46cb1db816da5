fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.2139323427303619, 0.518391424172039, -0.4241518373723082]
          orientation: [0, 0, 0.6522435716637809, 0.7580094479775791]
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.6522435716637809, 0.7580094479775791]
          position: [0.04089290876686466, 0.544493393451696, -0.5341518373723082]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [0.09309773502315656, 0.8905781462443468, -0.1741518373723082]
          orientation: [0, 0, 0.6522435716637809, 0.7580094479775791]
      id: side_back
    - primitive_poses:
        - position: [0.0558085734115195, 0.6433747513924534, 0.3758481626276919]
          orientation: [-0.2497512275355645, 0.2902501432601986, 0.6025329875792731, 0.7002379435311317]
      id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - orientation: [0, 0, 0.6522435716637809, 0.7580094479775791]
          position: [-0.01131191748942725, 0.1984086406590449, -0.2741518373723082]
      id: side_front
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
      primitive_poses:
        - position: [0.3869776615595157, 0.492288567195404, -0.1741518373723082]
          orientation: [0, 0, 0.6522435716637809, 0.7580094479775791]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
      primitive_poses:
        - position: [-0.3051918440257863, 0.596698219707988, -0.1741518373723082]
          orientation: [0, 0, 0.6522435716637809, 0.7580094479775791]
robot_model_name: panda
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]