%YAML:1.0
---
format: hybridcat-mlp
version: 1
feature: shape
labels:
   - circular
   - rectangular
target: 9.0000000000000002e-01
provenance: "hybridcat train: palette ranges, seed 2011, 3200 scenes of 640x480, hard-case rate 0.3, segmentation threshold 4.5, darkening weight 0.5"
scaler:
   mean: !!opencv-matrix
      rows: 1
      cols: 2
      dt: f
      data: [ 8.68382037e-01, 7.25866377e-01 ]
   scale: !!opencv-matrix
      rows: 1
      cols: 2
      dt: f
      data: [ 8.27626064e-02, 1.74269870e-01 ]
network:
   format: 3
   layer_sizes: [ 2, 2, 2 ]
   activation_function: SIGMOID_SYM
   f_param1: 1.
   f_param2: 1.
   min_val: -9.4999999999999996e-01
   max_val: 9.4999999999999996e-01
   min_val1: -9.7999999999999998e-01
   max_val1: 9.7999999999999998e-01
   training_params:
      train_method: RPROP
      dw0: 1.0000000000000001e-01
      dw_plus: 1.2000000000000000e+00
      dw_minus: 5.0000000000000000e-01
      dw_min: 1.1920928955078125e-07
      dw_max: 50.
      term_criteria:
         epsilon: 9.9999999999999995e-08
         iterations: 3000
   input_scale:
      - 1.
      - 0.
      - 1.
      - 0.
   output_scale:
      - 1.
      - 0.
      - 1.
      - 0.
   inv_output_scale:
      - 1.
      - 0.
      - 1.
      - 0.
   weights:
      -
         - -6.2281983703597161e+00
         - 8.5404345492103051e+00
         - 4.5390511765311485e+00
         - -5.4185291312521420e+00
         - 5.7323580681689423e-01
         - 3.0144460982126775e-01
      -
         - 1.5176948093145672e+00
         - -1.1976661700990761e+00
         - -1.3927797019006614e+00
         - 1.7111265110371705e+00
         - -4.0074367723937084e-02
         - 3.9463143776209374e-02
