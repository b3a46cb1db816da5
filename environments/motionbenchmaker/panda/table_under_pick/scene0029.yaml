robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.621852171693386, 0.7831346477842872]
          position: [0.0744701250334175, 0.8372504999622405, 0.3493708493919687]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - position: [-0.2356525459792593, 0.9122981955974023, 0.3993708493919686]
          orientation: [0, 0, 0.4052966639076405, 0.9141852187742575]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.4732679401963568, 0.8809185301617272]
          position: [0.2542792444826724, 1.249530499778341, 0.3993708493919686]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.2871458931809817, 1.108488024130063, 0.4493708493919686]
          orientation: [0, 0, 0.3741572784378694, 0.9273652629853928]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.109537756025986, 0.9939826356656295]
          position: [-0.2203552037137498, 0.6325811775036412, 0.4493708493919686]
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.6871538023658638, 0.7265119764285619]
          position: [0.3062498414060947, 0.6907954504629236, 0.4493708493919686]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3400376081533086, 0.9404118379951291]
          position: [-0.008077880300448648, 1.149413796507271, 0.4493708493919686]
      id: Object5
    - primitive_poses:
        - position: [-0.6135385898732607, 1.693989391625271, -0.1006291506080314]
          orientation: [0, 0, 0.621852171693386, 0.7831346477842872]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, 0.621852171693386, 0.7831346477842872]
          position: [-0.8174783676816559, 0.8174002250098815, -0.1006291506080314]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.621852171693386, 0.7831346477842872]
          position: [1.042240947066919, 1.308769811320524, -0.1006291506080314]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [0.8383011692585234, 0.4321806447051351, -0.1006291506080314]
          orientation: [0, 0, 0.621852171693386, 0.7831346477842872]
    - primitive_poses:
        - position: [0.1123812896926314, 1.063085018165203, 0.2493708493919686]
          orientation: [0, 0, 0.621852171693386, 0.7831346477842872]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
name: ""