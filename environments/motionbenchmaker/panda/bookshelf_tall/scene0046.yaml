world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.6637716762270512, 0.7479352658076306]
          position: [0.5609261150509179, 1.051286634963497, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.6637716762270512, 0.7479352658076306]
          position: [0.4361645546930089, 0.8647890378192506, 0.6799999999999999]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6637716762270512, 0.7479352658076306]
          position: [-0.3232062141334165, 0.75423001622362, 0.6799999999999999]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5432883133065585, 1.053397208718813, 0.08000000000000007]
          orientation: [0, 0, 0.6637716762270512, 0.7479352658076306]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [0.2429980510717906, 0.8879037183706114, 0.08000000000000007]
          orientation: [0, 0, 0.6637716762270512, 0.7479352658076306]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4991371426088356, 0.6558268063591175, 0.08000000000000007]
          orientation: [0, 0, 0.6637716762270512, 0.7479352658076306]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5909435554127183, 1.047694689507502, 0.3800000000000001]
          orientation: [0, 0, 0.6637716762270512, 0.7479352658076306]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1161404203987912, 0.9308789282860155, 0.3800000000000001]
          orientation: [0, 0, 0.6637716762270512, 0.7479352658076306]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1310444732083764, 0.7312355675360487, 0.3800000000000001]
          orientation: [0, 0, 0.6637716762270512, 0.7479352658076306]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.1606378962884017, 1.19989930828132, 0]
          orientation: [0, 0, 0.663771676227051, 0.7479352658076306]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.1606378962884017, 1.19989930828132, 0.3]
          orientation: [0, 0, 0.663771676227051, 0.7479352658076306]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.1606378962884017, 1.19989930828132, 0.6000000000000001]
          orientation: [0, 0, 0.663771676227051, 0.7479352658076306]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.1606378962884017, 1.19989930828132, 0.9000000000000001]
          orientation: [0, 0, 0.663771676227051, 0.7479352658076306]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.6570961413828577, 1.140492146442589, 0.12]
          orientation: [0, 0, 0.663771676227051, 0.7479352658076306]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3358203488060542, 1.259306470120051, 0.12]
          orientation: [0, 0, 0.663771676227051, 0.7479352658076306]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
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