%YAML:1.0
---
format: hybridcat-mlp
version: 1
feature: shape
labels:
   - circular
   - rectangular
target: 9.0000000000000002e-01
provenance: "hybridcat train: palette ranges, seed 2011, 3200 scenes of 640x480, hard-case rate 0.3, segmentation threshold 4.5, darkening weight 0.5, plus 276 photographs of labels.csv weighted 20"
scaler:
   mean: !!opencv-matrix
      rows: 1
      cols: 2
      dt: f
      data: [ 8.44567537e-01, 7.45173454e-01 ]
   scale: !!opencv-matrix
      rows: 1
      cols: 2
      dt: f
      data: [ 8.21362585e-02, 1.65902048e-01 ]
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
         - 9.7277222425962007e-01
         - 1.1337207957548864e+01
         - 6.4802261810896509e+00
         - -5.2688986474511648e+00
         - 1.1878030710648638e+01
         - -1.9802192256140076e+00
      -
         - 2.2115742349514411e+00
         - -2.2027368250477477e+00
         - -2.9161414076551484e+00
         - 2.9132343683772013e+00
         - -2.1764044190622820e+00
         - 2.1678572720627587e+00
