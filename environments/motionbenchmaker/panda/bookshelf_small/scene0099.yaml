robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
allowed_collision_matrix:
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
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.5449683066302732, 0.8384566445371714]
          position: [0.2797476682974039, -1.068054144387274, 0.4207531208847507]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.5449683066302732, 0.8384566445371714]
          position: [0.4552236849936261, -0.7712414503990241, 0.4207531208847507]
      id: Can2
    - primitive_poses:
        - position: [0.5226312677664524, -0.5224422666886942, 0.4207531208847507]
          orientation: [0, 0, -0.5449683066302732, 0.8384566445371714]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5124190365120274, -1.07410644463319, 0.3407531208847506]
          orientation: [0, 0, -0.5449683066302732, 0.8384566445371714]
    - primitive_poses:
        - orientation: [0, 0, -0.5449683066302732, 0.8384566445371714]
          position: [0.5124190365120274, -1.07410644463319, 0.6407531208847507]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - orientation: [0, 0, -0.5449683066302732, 0.8384566445371714]
          position: [0.05548673875570415, -1.277115989401723, 0.4907531208847505]
    - primitive_poses:
        - position: [0.9693513342683505, -0.8710968998646579, 0.4907531208847505]
          orientation: [0, 0, -0.5449683066302732, 0.8384566445371714]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""