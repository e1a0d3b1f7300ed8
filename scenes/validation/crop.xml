<?xml version="1.0" encoding="utf-8"?>
<!-- filters.xml through a crop window of a larger film whose edges cut the lamp and the sphere, with sample_border and an XYZA pixel format: the image is the 40 x 28 window at (14, 6) of a 64 x 48 film. The harness renders a cropped film at its own size. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
        <default name="max_depth" value="-1"/>
    <default name="filter" value="gaussian"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4" target="0, 0.8, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <integer name="crop_offset_x" value="14"/>
            <integer name="crop_offset_y" value="6"/>
            <integer name="crop_width" value="40"/>
            <integer name="crop_height" value="28"/>
            <boolean name="sample_border" value="true"/>
            <string name="pixel_format" value="xyza"/>
            <rfilter type="$filter"/>
        </film>
    </sensor>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.4"/><translate value="0.6, 1.3, -0.8"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="6, 6, 6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.9, 0.9"/></bsdf>
    </shape>
</scene>
