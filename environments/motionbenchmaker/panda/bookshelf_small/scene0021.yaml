name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - position: [-0.04137239235012447, 1.08358961416472, 0.04144930604433572]
          orientation: [0, 0, 0.611032193415611, 0.791605746953436]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.611032193415611, 0.791605746953436]
          position: [0.360626882702131, 0.7715984770780701, 0.04144930604433572]
    - primitive_poses:
        - position: [0.1515627286554286, 0.6195937130792097, 0.04144930604433572]
          orientation: [0, 0, 0.611032193415611, 0.791605746953436]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.3418355709148267, 1.086630103529598, -0.03855069395566435]
          orientation: [0, 0, 0.611032193415611, 0.791605746953436]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, 0.611032193415611, 0.791605746953436]
          position: [0.3418355709148267, 1.086630103529598, 0.2614493060443357]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [0.8255321667961878, 0.9599904449198908, 0.1114493060443356]
          orientation: [0, 0, 0.611032193415611, 0.791605746953436]
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.611032193415611, 0.791605746953436]
          position: [-0.1418610249665343, 1.213269762139306, 0.1114493060443356]
robot_model_name: panda