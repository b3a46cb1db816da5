robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.6797872224861736, 0.9321267262823498, 0.6799999999999999]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
          position: [0.5124111497551733, 0.822465081989213, 0.6799999999999999]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
          position: [0.5270974591476335, 0.4533018733133114, 0.6799999999999999]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - position: [0.7484021057899731, 0.8343268988297879, 0.08000000000000007]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
          position: [0.8546508041916722, 0.3346557680373442, 0.08000000000000007]
    - primitive_poses:
        - position: [0.6712207418289176, 0.2478765851040715, 0.08000000000000007]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.036683074611991, 0.4234272856391679, 0.3800000000000001]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
    - primitive_poses:
        - position: [0.6709361427492848, 0.5965123992002856, 0.3800000000000001]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5188943616413373, 0.4649941109454911, 0.3800000000000001]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9910155498491775, 0.6626343094090056, 0]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.9910155498491775, 0.6626343094090056, 0.3]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9910155498491775, 0.6626343094090056, 0.6000000000000001]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9910155498491775, 0.6626343094090056, 0.9000000000000001]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
          position: [1.278181943761165, 0.2533233491262581, 0.12]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.7038491559371894, 1.071945269691753, 0.12]
          orientation: [0, 0, 0.3011462098669889, 0.953577978081891]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
name: ""