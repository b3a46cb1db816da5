robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.086596524289902, 0.9962434652136537]
          position: [0.8475362175395925, 0.3227878726396088, 0.2026592587146774]
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.7192361783623316, 0.6947656581429082]
          position: [0.5565745470342238, 0.644564633225514, 0.2526592587146773]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4686006022600223, 0.8834101400604051]
          position: [1.360550288940093, 0.4014883136731719, 0.2526592587146773]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.1777306952582605, 0.9840791634634968]
          position: [1.12030332455851, 0.0667791181166284, 0.3026592587146774]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [0, 0, -0.4646521774490312, 0.8854932828609566]
          position: [0.5663574982133514, 0.4139980632641433, 0.3026592587146774]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - position: [0.7056518743925595, 0.002834135582461497, 0.3026592587146774]
          orientation: [0, 0, -0.04081374145656826, 0.9991667721198081]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [0.9497425284199036, 0.4423441815897837, 0.3026592587146774]
          orientation: [0, 0, -0.2866091410329794, 0.9580475981266995]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.314692138936516, 1.226306598425416, -0.2473407412853227]
          orientation: [0, 0, 0.086596524289902, 0.9962434652136537]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, 0.086596524289902, 0.9962434652136537]
          position: [0.4281902633708804, 1.071018399844161, -0.2473407412853227]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.086596524289902, 0.9962434652136537]
          position: [1.608014291812219, -0.4481969443096731, -0.2473407412853227]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.7215124162465834, -0.6034851428909276, -0.2473407412853227]
          orientation: [0, 0, 0.086596524289902, 0.9962434652136537]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.01810227759155, 0.311410727767244, 0.1026592587146773]
          orientation: [0, 0, 0.086596524289902, 0.9962434652136537]
      id: table_top
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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