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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.47067961285134, -0.2941617287813097, -0.4315666601463609]
          orientation: [0, 0, -0.3140096963014062, 0.9494197757729184]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.3140096963014062, 0.9494197757729184]
          position: [0.455318654234545, -0.3148437078520974, -0.541566660146361]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.7362971916746339, -0.5235326186691995, -0.1815666601463609]
          orientation: [0, 0, -0.3140096963014062, 0.9494197757729184]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0.1202377616529002, 0.3635432601366548, -0.2900775241965528, 0.8770599800685875]
          position: [0.5355982363602847, -0.3744691109426981, 0.3684333398536391]
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
      primitive_poses:
        - orientation: [0, 0, -0.3140096963014062, 0.9494197757729184]
          position: [0.1743401167944559, -0.1061547970349952, -0.281566660146361]
    - primitive_poses:
        - position: [0.2466297434174427, -0.5958222452921864, -0.1815666601463609]
          orientation: [0, 0, -0.3140096963014062, 0.9494197757729184]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.3140096963014062, 0.9494197757729184]
          position: [0.6640075650516473, -0.03386517041200834, -0.1815666601463609]
name: ""