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
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.8168955449757043, 0.3931173680187427, 0.3136193724763435]
          orientation: [0, 0, 0.1997774454748414, 0.9798412995376071]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.07246478704958959, 0.9973709714233002]
          position: [0.6735588916379471, 0.8162215961398327, 0.3636193724763435]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.6911322371306039, 0.7227283243369163]
          position: [1.252166735786128, 0.5437393422958281, 0.3636193724763435]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitive_poses:
        - position: [1.038081153112727, 0.2582895960034149, 0.4136193724763435]
          orientation: [0, 0, -0.4061946284421409, 0.9137865854917937]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [0, 0, -0.4290927838532649, 0.9032604180661606]
          position: [0.6439718845001936, 0.5495387203378298, 0.4136193724763435]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - position: [0.8429821831147526, 0.1652384460878034, 0.4136193724763435]
          orientation: [0, 0, -0.02703150219489271, 0.999634582179452]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [1.043304827187575, 0.6180058696674815, 0.4136193724763435]
          orientation: [0, 0, -0.02148048749074018, 0.9997692677098853]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.119650145897066, 1.436827346622292, -0.1363806275236565]
          orientation: [0, 0, 0.1997774454748414, 0.9798412995376071]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.1997774454748414, 0.9798412995376071]
          position: [0.2914899957938815, 1.084477001396022, -0.1363806275236565]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.785200797991131, -0.1274751591281669, -0.1363806275236565]
          orientation: [0, 0, 0.1997774454748414, 0.9798412995376071]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.9570406478879465, -0.4798255043544367, -0.1363806275236565]
          orientation: [0, 0, 0.1997774454748414, 0.9798412995376071]
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [1.038345396892506, 0.4785009211339278, 0.2136193724763435]
          orientation: [0, 0, 0.1997774454748414, 0.9798412995376071]
name: ""
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world