robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.4115924616998229, -0.8067750230124077, 0.2946690081338929]
          orientation: [0, 0, -0.5092315906379224, 0.8606295295284561]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.6700300965163835, -0.4857697333523563, 0.3446690081338928]
          orientation: [-0, -0, -0.8722529685648339, 0.4890549650395494]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1505829748340742, 0.9885973739041191]
          position: [0.6924215467413121, -1.337893738936692, 0.3446690081338928]
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.3978588231126164, -0.9750819029382798, 0.3946690081338928]
          orientation: [0, 0, -0.7051037045474741, 0.7091041995598591]
      id: Object2
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.5980558442504393, -0.481787556288067, 0.3946690081338928]
          orientation: [0, 0, -0.3585130145139745, 0.9335247283409812]
    - primitive_poses:
        - orientation: [0, 0, -0.4841222744913306, 0.8750003561949794]
          position: [0.1280929576908517, -0.6330810833325236, 0.3946690081338928]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitive_poses:
        - position: [0.7600802612238297, -0.8032880676474757, 0.3946690081338928]
          orientation: [0, 0, -0.8287561394568258, 0.5596099188833397]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5092315906379223, 0.8606295295284561]
          position: [1.51382603625944, -0.9470944715704444, -0.1553309918661072]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.5092315906379223, 0.8606295295284561]
          position: [1.080596299485971, -0.158226931881308, -0.1553309918661072]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, -0.5092315906379223, 0.8606295295284561]
          position: [0.02374290573551632, -1.765417307698108, -0.1553309918661072]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitive_poses:
        - orientation: [0, 0, -0.5092315906379223, 0.8606295295284561]
          position: [-0.4094868310379526, -0.9765497680089714, -0.1553309918661072]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.5521696026107439, -0.961822119789708, 0.1946690081338928]
          orientation: [0, 0, -0.5092315906379223, 0.8606295295284561]
name: ""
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world