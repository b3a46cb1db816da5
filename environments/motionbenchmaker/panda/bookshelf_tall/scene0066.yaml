name: ""
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
          position: [0.6027305347214655, -1.15145424025643, 0.6799999999999999]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
          position: [0.3008323318633426, -1.096841160624953, 0.6799999999999999]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
          position: [0.5975580969700716, -0.6905858334614182, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4250526327642531, -1.2558253649099, 0.08000000000000007]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4410505590709384, -1.014474507769625, 0.08000000000000007]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3842516979829881, -0.8158857639132374, 0.08000000000000007]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7573473835805432, -1.060629583796428, 0.3800000000000001]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3822094990955022, -1.049038781310617, 0.3800000000000001]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3254536059938244, -0.850424797303361, 0.3800000000000001]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7130405511698903, -1.202632893360282, 0]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7130405511698903, -1.202632893360282, 0.3]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7130405511698903, -1.202632893360282, 0.6000000000000001]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
    - primitive_poses:
        - position: [0.7130405511698903, -1.202632893360282, 0.9000000000000001]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.2819194611127359, -1.455881004326447, 0.12]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.144161641227045, -0.9493847823941172, 0.12]
          orientation: [0, 0, -0.496741269710737, 0.8678986755181534]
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []