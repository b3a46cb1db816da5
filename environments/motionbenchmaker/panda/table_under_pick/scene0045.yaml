robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5861678184080157, 0.8101896621549717]
          position: [0.2088690336812729, 0.8614002860712301, 0.3551361301541796]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.8490298728363925, 0.5283448448044309]
          position: [-0.212333432693239, 0.9391611432861904, 0.4051361301541795]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.6382160501983312, 0.769857307083099]
          position: [0.4352970850778758, 1.371271144831837, 0.4051361301541795]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - position: [0.4242113758598668, 0.8889470811552145, 0.4551361301541795]
          orientation: [0, 0, 0.05524115652926112, 0.998473041511542]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [-0.09548185861823866, 0.7620364852070409, 0.4551361301541795]
          orientation: [0, 0, 0.236645493989959, 0.9715960632764257]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.4152941697082038, 0.909687172937144]
          position: [0.4020563089484954, 0.6693983515440458, 0.4551361301541795]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.1314248718227911, 0.9872916821111252, 0.4551361301541795]
          orientation: [0, 0, 0.02434607286028363, 0.9997035904388268]
      id: Object5
    - primitive_poses:
        - position: [-0.3846235034801961, 1.724018563548069, -0.09486386984582051]
          orientation: [0, 0, 0.5861678184080158, 0.8101896621549718]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.6661566230732133, 0.8691857713762757, -0.09486386984582051]
          orientation: [0, 0, 0.5861678184080158, 0.8101896621549718]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.230060659510968, 1.192233782094592, -0.09486386984582051]
          orientation: [0, 0, 0.5861678184080158, 0.8101896621549718]
    - primitive_poses:
        - orientation: [0, 0, 0.5861678184080158, 0.8101896621549718]
          position: [0.948527539917951, 0.3374009899227989, -0.09486386984582051]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.5861678184080158, 0.8101896621549718]
          position: [0.2819520182188774, 1.030709776735434, 0.2551361301541795]